// What a layer above the engine watches and steers during a run (the flume layer's jump monitor,
// flume/flume_observer.hpp). The run driver (engine/run.hpp) calls it at fixed points and writes
// what it returns; it knows nothing else of it.
//   columns / sample   series.csv columns after the engine's, and their values with every row
//                      (`average`: at or after time.average_from)
//   control            after every sample: set boundary and body velocities through the engine's
//                      setters (EngineBase::set_inlet_velocity, set_outlet_velocity,
//                      Simulation::set_body_velocity)
//   stop_due           after every step's outputs: the run may end before time.end (its goal
//                      reached: a flume's jump.stop_when_steady); summary.json's stopped_when_steady
//   output table       rows appended to one CSV file at every output time (time.output_interval)
//   finish             at the end: its files written into the run folder, its summary block, the
//                      report lines the command line prints
//   save / load state  its part of a checkpoint, bit for bit
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "froude/io/binary_archive.hpp"
#include "froude/io/json.hpp"

namespace froude {

class Simulation;

// What an observer hands back at the end of a run.
struct ObserverSummary {
  std::string key;      // summary.json's key for `block` ("jump")
  io::Json block;
  std::string report;         // printed at the end of the run
  std::string report_detail;  // printed with --verbose
  std::vector<std::pair<std::string, std::string>> files;  // summary.json "files": name -> file
  std::vector<std::pair<std::string, std::size_t>> rows;   // summary.json "file_rows": file -> data rows
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual std::vector<std::string> columns() const = 0;
  virtual std::vector<double> sample(Simulation& sim, bool average) = 0;
  virtual void control(Simulation& sim) = 0;
  virtual bool stop_due() const = 0;
  // The file of the rows at every output time ("": none), its columns and the rows now.
  virtual std::string output_file() const = 0;
  virtual std::vector<std::string> output_columns() const = 0;
  virtual std::vector<std::vector<double>> output_rows(const Simulation& sim) const = 0;
  // `status` is the run's ("completed", "interrupted", "unstable"); `stopped_at` the time stop_due()
  // ended it (NaN: it did not).
  virtual ObserverSummary finish(Simulation& sim, const std::filesystem::path& dir, std::string_view status,
                                 double stopped_at) = 0;
  virtual void save_state(io::BinaryWriter& out) = 0;
  virtual void load_state(io::BinaryReader& in) = 0;
};

}  // namespace froude
