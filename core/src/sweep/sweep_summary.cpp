#include "sweep/sweep_summary.hpp"

#include "sweep/sweep_grid.hpp"

#include <fstream>

namespace sloshwing::sweep {
namespace fs = std::filesystem;
namespace {

const char* status_of(int exit_code) {
  switch (exit_code) {
    case 0: return "ok";
    case 2: return "bad-input";
    case 3: return "unstable";
    case -1: return "not-run";
    default: return "failed";
  }
}

}  // namespace

fs::path write_summary(const SweepOptions& o, const std::vector<SweepPoint>& points,
                       const analysis::ResponseOptions& response) {
  const fs::path file = o.out_dir / "summary.csv", tmp = o.out_dir / "summary.csv.tmp";
  std::ofstream out(tmp);
  out << "point";
  for (const auto& a : o.axes) out << "," << a.key;
  out << ",exit_code,status,steps,t_end,quantity,growth_rate,damping_ratio,frequency,response,amplitude,shape,peak,"
         "envelope_period\n";
  for (const auto& p : points) {
    const fs::path dir = point_directory(o.out_dir, p.index);
    const int code = finished_exit_code(dir);
    out << p.index;
    for (const auto& [key, value] : p.assignments) out << "," << value;
    out << "," << code << "," << status_of(code);
    const fs::path history = dir / "history.h5";
    bool analysed = false;
    if ((code == 0 || code == 3) && fs::exists(history)) {
      try {
        const auto summary = analysis::analyze_history(history, response);
        const auto& q = summary.quantities.front();
        out << "," << summary.steps << "," << format_value(summary.t_end) << "," << q.name << ","
            << format_value(q.rms_growth) << "," << format_value(q.fit.damping_ratio) << ","
            << format_value(q.fit.frequency) << "," << analysis::response_kind_name(q.kind) << ","
            << format_value(q.amplitude) << "," << analysis::cycle_shape_name(q.shape) << "," << format_value(q.peak)
            << "," << (q.beating.beating ? format_value(q.beating.envelope_period) : "");
        analysed = true;
      } catch (const std::exception&) {
        // A history that cannot be analysed (too short) leaves the columns empty.
      }
    }
    if (!analysed) out << ",,,,,,,,,,,";
    out << "\n";
  }
  out.close();
  fs::rename(tmp, file);
  return file;
}

}  // namespace sloshwing::sweep
