#include "run/logging.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

namespace sloshwing {

void setup_console_logging(Verbosity verbosity) {
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  console->set_pattern("%^%l%$: %v");
  auto logger = std::make_shared<spdlog::logger>("sloshwing", console);
  const auto level = verbosity == Verbosity::quiet     ? spdlog::level::warn
                     : verbosity == Verbosity::verbose ? spdlog::level::debug
                                                       : spdlog::level::info;
  console->set_level(level);
  logger->set_level(spdlog::level::debug);
  logger->flush_on(spdlog::level::warn);
  spdlog::set_default_logger(logger);
}

void add_log_file(const std::filesystem::path& file, bool append) {
  auto sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(file.string(), !append);
  sink->set_pattern("[%Y-%m-%d %H:%M:%S.%e] %l: %v");
  // The file keeps everything, including the per-iteration residuals, whatever -q or -v say.
  sink->set_level(spdlog::level::debug);
  spdlog::default_logger()->sinks().push_back(sink);
  spdlog::default_logger()->flush_on(spdlog::level::info);
}

}  // namespace sloshwing
