#include "froude/flume/flume_run.hpp"

#include <cmath>
#include <memory>
#include <utility>

#include "froude/flume/flume_scene.hpp"
#include "froude/flume/jump_monitor.hpp"
#include "froude/flume/jump_report.hpp"

namespace froude {

namespace {

// The flume's observer: the JumpMonitor behind the run driver's interface, and at the end the
// engineer's report and verdict on the summary's "jump" block.
class FlumeObserver final : public RunObserver {
 public:
  FlumeObserver(const Simulation& sim, const geometry::FlumeLayout& layout) : monitor_(sim, layout) {}

  std::vector<std::string> columns() const override { return monitor_.columns(); }
  std::vector<double> sample(Simulation& sim, bool average) override { return monitor_.sample(sim, average); }
  void control(Simulation& sim) override { monitor_.control(sim); }
  bool stop_due() const override { return monitor_.steady_stop_due(); }
  std::string output_file() const override { return "surface_profiles.csv"; }
  std::vector<std::string> output_columns() const override { return {"time", "x", "eta", "depth", "u_surface"}; }
  std::vector<std::vector<double>> output_rows(const Simulation& sim) const override { return monitor_.surface_rows(sim); }
  void save_state(io::BinaryWriter& out) override { monitor_.save_state(out); }
  void load_state(io::BinaryReader& in) override { monitor_.load_state(in); }

  ObserverSummary finish(Simulation& sim, const std::filesystem::path& dir, std::string_view status,
                        double stopped_at) override {
    ObserverSummary end;
    end.key = "jump";
    end.block = monitor_.finish(sim, dir, end.report_detail);
    if (std::isfinite(stopped_at)) end.block["stopped_when_steady"] = stopped_at;
    // The engineer's report and the verdict (steady, warnings); the research lines go to --verbose.
    JumpContext jc = jump_context(sim.spec());
    jc.status = std::string(status);
    const JumpVerdict v = judge_jump(end.block, jc);
    end.report = engineer_report(end.block, jc, v);
    end.block["steady"] = v.steady;
    io::Json w = io::Json::array();
    for (const auto& s : v.warnings) w.push_back(s);
    end.block["warnings"] = w;
    end.files = {{"jump_profile", "jump_profile.csv"}, {"bed_shear", "bed_shear.csv"},
                 {"surface_profiles", "surface_profiles.csv"}};
    if (sim.spec().jump && !sim.spec().jump->velocity_stations.empty())
      end.files.emplace_back("velocity_profiles", "velocity_profiles.csv");
    end.rows = monitor_.written_rows();
    return end;
  }

 private:
  JumpMonitor monitor_;
};

}  // namespace

RunSetup flume_run_setup(const CaseSpec& spec) {
  RunSetup setup;
  FlumeScene fs = flume_scene(spec);
  if (!fs.layout) return setup;
  setup.derived_toml = flume_derived_toml(spec, fs);
  setup.scene = std::move(fs.scene);
  auto layout = std::make_shared<const geometry::FlumeLayout>(std::move(*fs.layout));
  setup.observer = [layout](const Simulation& sim) -> std::unique_ptr<RunObserver> {
    return std::make_unique<FlumeObserver>(sim, *layout);
  };
  return setup;
}

RunResult run_flume_case(const CaseSpec& spec, const RunOptions& options) {
  return run_case(spec, options, flume_run_setup(spec));
}

RunResult resume_flume_run(const std::filesystem::path& run_dir, RunOptions options) {
  return resume_run(run_dir, std::move(options), flume_run_setup);
}

}  // namespace froude
