#pragma once
// Writes plugin datasets as VTK XML files plus one ParaView .pvd collection per series, so a run
// can be opened as a time series while it is still going (or after it was killed).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <sloshwing/output.hpp>

namespace sloshwing::io {

class VtkSeriesWriter : public sloshwing::FieldSink {
 public:
  // Files go to output_dir/vtk/<prefix>_<series>_<step, 6 digits>.vtp (.vtu when
  // dataset.unstructured), and output_dir/<prefix>_<series>.pvd lists every snapshot so far with
  // paths relative to output_dir, so the output directory can be moved as a whole.
  explicit VtkSeriesWriter(std::filesystem::path output_dir);

  // Sets the role prefix ("structure", "fuel", "aerodynamics"), step and time for later add()s.
  void begin_snapshot(const std::string& prefix, long step, double time);

  // Writes the dataset and atomically rewrites its series' .pvd. Throws std::runtime_error when
  // the dataset is inconsistent (array sizes, offsets, connectivity) or a file cannot be written.
  void add(const std::string& series, Dataset dataset) override;

  // For restarts: reads the .pvd files an earlier run left in output_dir, forgets snapshots
  // later than `time` (1e-12 relative tolerance) and rewrites them. Call before any add().
  void resume_at(double time);

  // Paths of the .pvd files written so far.
  std::vector<std::filesystem::path> series_files() const;

 private:
  struct Entry {
    double time;
    std::string file;  // relative to output_dir_, '/' separated
  };

  void write_pvd(const std::string& name) const;

  std::filesystem::path output_dir_;
  std::string prefix_;
  long step_ = -1;
  double time_ = 0;
  bool added_ = false;                                // resume_at() after add() would drop snapshots of this run
  std::map<std::string, std::vector<Entry>> series_;  // key: "<prefix>_<series>"
};

}  // namespace sloshwing::io
