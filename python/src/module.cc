// The C++ side of the Python module `dodgebench` (python/dodgebench/ is the Python side): the
// training environment (training/env.h, the evaluator's own EpisodeStepper) and the experts'
// labels, with NumPy views over the environment's buffers. Errors of input (InputError) reach
// Python as ValueError with the message the command-line tool gives.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "dodge/evaluation/run.h"
#include "dodge/evaluation/suite.h"
#include "dodge/physics/errors.h"
#include "dodge/physics/vehicle.h"
#include "dodge/policies/load.h"
#include "dodge/policies/torch_runtime.h"
#include "dodge/training/env.h"

namespace py = pybind11;

namespace dodge {
namespace {

// A read-only NumPy view of `data` (rows x cols, or rows when cols is 0), kept alive by `owner`.
template <typename T>
py::array View(const std::vector<T>& data, size_t rows, size_t cols, py::handle owner) {
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(rows)};
  std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(sizeof(T) * std::max<size_t>(cols, 1))};
  if (cols > 0) {
    shape.push_back(static_cast<py::ssize_t>(cols));
    strides.push_back(sizeof(T));
  }
  py::array a(py::dtype::of<T>(), shape, strides, data.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

class Environment {
 public:
  Environment(const std::string& environment_yaml, const std::string& vehicle)
      : vehicle_(VehicleParams::Load(vehicle)),
        env_(std::make_unique<VecEnv>(ParseEnvConfig(environment_yaml, "VecEnv"), vehicle_)) {}

  int num_envs() const { return env_->num_envs(); }
  size_t rows() const { return static_cast<size_t>(env_->num_envs()); }
  size_t obs_size() const { return env_->obs_size(); }
  int action_size() const { return env_->action_map().size(); }
  std::string action_mode() const { return env_->action_map().config.ModeName(); }
  int candidates() const { return static_cast<int>(env_->action_map().candidates.size()); }
  std::string describe() const { return env_->layout().Describe(); }
  // The ctbr action's map to a command: thrust = max(0, hover + a0 * scale), rates = a1..3 *
  // rate_scale (the exported module of a Python policy applies the same).
  py::dict ctbr_scales() const {
    const ActionMap& m = env_->action_map();
    py::dict d;
    d["thrust_hover"] = m.thrust_hover;
    d["thrust_scale"] = m.thrust_scale;
    d["rate_scale"] = std::vector<double>{m.rate_scale.x(), m.rate_scale.y(), m.rate_scale.z()};
    return d;
  }
  double total_steps() const { return total_steps_; }
  const VecEnv& env() const { return *env_; }

  void Reset(std::optional<uint64_t> seed) {
    env_->ResetAll(seed);
    if (labeler_) labeler_ = std::make_unique<ExpertLabeler>(expert_, *env_);
  }

  // The binding checks the input and releases the GIL while these run.
  void Step(const float* actions) {
    env_->Step(actions, total_steps_);
    Stepped();
  }
  void StepCommands(const double* commands) {
    env_->StepCommands(commands, total_steps_);
    Stepped();
  }

  const std::vector<float>& ExpertActions(const std::string& name) {
    if (!labeler_ || name != expert_name_) {
      expert_ = LoadPolicy(name, vehicle_);
      env_->SetLabelLayout(expert_->spec().observation);
      labeler_ = std::make_unique<ExpertLabeler>(expert_, *env_);
      expert_name_ = name;
    }
    return labeler_->Label(*env_);
  }

 private:
  VehicleParams vehicle_;
  std::unique_ptr<VecEnv> env_;
  double total_steps_ = 0.0;
  std::string expert_name_;
  std::shared_ptr<const Policy> expert_;
  std::unique_ptr<ExpertLabeler> labeler_;

  // The expert forgets the episodes that just ended.
  void Stepped() {
    total_steps_ += env_->num_envs();
    if (!labeler_) return;
    for (size_t i = 0; i < rows(); ++i)
      if (env_->end_codes()[i] >= 0) labeler_->EpisodeEnded(i);
  }
};

// Throws unless `a` holds (rows, columns) finite values (or `rows` values when `flat` allows a
// single column to come as a vector), naming `what` and `unit` in the message.
template <typename T>
const T* Checked(const py::array_t<T, py::array::c_style | py::array::forcecast>& a, size_t rows,
                 size_t columns, const std::string& what, const std::string& unit, bool flat) {
  const auto n = static_cast<py::ssize_t>(rows), k = static_cast<py::ssize_t>(columns);
  const bool vector = flat && k == 1 && a.ndim() == 1 && a.shape(0) == n;
  if (!vector && !(a.ndim() == 2 && a.shape(0) == n && a.shape(1) == k)) {
    std::string shape;
    for (py::ssize_t d = 0; d < a.ndim(); ++d)
      shape += (d ? ", " : "") + std::to_string(a.shape(d));
    throw InputError(what + ": expected shape (" + std::to_string(n) + ", " + std::to_string(k) +
                     ")" + unit + ", found (" + shape + ")");
  }
  const T* data = a.data();
  for (py::ssize_t i = 0; i < n * k; ++i)
    if (!std::isfinite(data[i]))
      throw InputError(what + "[" + std::to_string(i / k) + ", " + std::to_string(i % k) +
                       "]: expected a finite number, found " +
                       std::to_string(static_cast<double>(data[i])));
  return data;
}

// A Python callable as a policy: obs (1, D) float64 -> 4 command values (thrust m/s^2, body
// rates rad/s); its `reset()`, if it has one, at each episode start. Called with the GIL held,
// so episodes of such a policy run one at a time.
class CallablePolicy final : public Policy {
 public:
  CallablePolicy(py::object fn, PolicySpec spec) : fn_(std::move(fn)), spec_(std::move(spec)) {}
  ~CallablePolicy() override {
    py::gil_scoped_acquire gil;
    fn_ = py::object();
  }
  const PolicySpec& spec() const override { return spec_; }
  std::unique_ptr<PolicyState> NewEpisode() const override {
    py::gil_scoped_acquire gil;
    try {
      if (py::hasattr(fn_, "reset")) fn_.attr("reset")();
    } catch (py::error_already_set& e) {
      throw std::runtime_error(std::string("reset() raised ") + e.what());
    }
    return std::make_unique<PolicyState>();
  }
  Command<double> Act(const double* observation, PolicyState*) const override {
    py::gil_scoped_acquire gil;
    try {
      const auto n = static_cast<py::ssize_t>(spec_.observation.Size());
      py::array_t<double> obs({py::ssize_t{1}, n});
      std::copy(observation, observation + n, obs.mutable_data());
      const auto out =
          py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(fn_(obs));
      if (!out || out.size() != 4)
        throw std::runtime_error("the policy returned " +
                                 (out ? std::to_string(out.size()) : std::string("no array")) +
                                 " values; expected 4 (thrust, body rates)");
      const double* c = out.data();
      return Command<double>::Ctbr(c[0], Eigen::Vector3d(c[1], c[2], c[3]));
    } catch (py::error_already_set& e) {
      throw std::runtime_error(std::string("the policy raised ") + e.what());
    }
  }

 private:
  py::object fn_;
  PolicySpec spec_;
};

// `dodgebench run` of one policy as a library call: the same loading, delays and RunBenchmark;
// the run folder `out` gets the same episodes.csv and summary.csv rows.
void Evaluate(py::object policy, const std::vector<std::string>& suites,
              const std::string& collision, int episodes_per_scenario, int threads, uint64_t seed,
              const std::string& out, const std::string& vehicle_name, const std::string& name,
              const std::string& observation, bool progress, bool resume) {
  const VehicleParams vehicle = VehicleParams::Load(vehicle_name);
  RunConfig config;
  for (const std::string& s : suites) config.suites.push_back(LoadSuiteByName(s));
  config.episodes_per_scenario = episodes_per_scenario;
  config.threads = threads;
  config.seed = seed;
  config.episode.mode = ParseCollisionMode(collision);
  config.out_dir = out;
  config.progress = progress;
  config.resume = resume;
  NamedPolicy p;
  if (py::isinstance<py::str>(policy)) {
    p.label = policy.cast<std::string>();
    p.policy = LoadPolicy(p.label, vehicle);
  } else {
    PolicySpec spec;
    spec.name = name;
    spec.source = "python:" + name;
    spec.observation = ParseObservationLayout(observation, "evaluate: observation");
    spec.runtime = "Python callable";
    p.label = spec.source;
    p.policy = std::make_shared<CallablePolicy>(policy, spec);
    config.threads = 1;
  }
  p.action_delay_steps = p.policy->spec().action_delay_steps.value_or(1);
  std::ostringstream h;
  h << "# dodgebench (Python module)\n";
  h << "# vehicle: " << vehicle.name() << " (" << vehicle.source() << ")\n";
  h << "# collision backends: " << CollisionBackendDescription() << "\n";
  config.header_comment = h.str();
  py::gil_scoped_release release;
  RunBenchmark(config, {p}, vehicle);
}

// A method returning a read-only view of one of the environment's buffers: one row per
// environment, of obs_size() values (`per_observation`), `columns` values, or one value.
template <typename Get>
auto Buffer(Get get, bool per_observation = false, size_t columns = 0) {
  return [get, per_observation, columns](py::object self) {
    const auto& e = self.cast<const Environment&>();
    return View(get(e.env()), e.rows(), per_observation ? e.obs_size() : columns, self);
  };
}

}  // namespace
}  // namespace dodge

PYBIND11_MODULE(_dodgebench, m) {
  using dodge::Buffer;
  using dodge::Environment;
  using dodge::VecEnv;
  m.doc() = "dodgebench's C++ core; use the `dodgebench` package";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const dodge::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  dodge::SetTorchThreads(1);
  m.def("evaluate", &dodge::Evaluate, py::arg("policy"), py::arg("suites"), py::arg("collision"),
        py::arg("episodes_per_scenario"), py::arg("threads"), py::arg("seed"), py::arg("out"),
        py::arg("vehicle"), py::arg("name"), py::arg("observation"), py::arg("progress"),
        py::arg("resume"));
  m.def(
      "check_policy",
      [](const std::string& file, const std::string& vehicle) {
        const auto p = dodge::LoadPolicy(file, dodge::VehicleParams::Load(vehicle));
        return p->spec().observation.Describe();
      },
      py::arg("file"), py::arg("vehicle"));
  m.def("episode_ends", [] {
    std::vector<std::string> names;
    for (int k = 0; k <= static_cast<int>(dodge::EpisodeEnd::kDiverged); ++k)
      names.push_back(dodge::ToString(static_cast<dodge::EpisodeEnd>(k)));
    return names;
  });
  py::class_<Environment>(m, "Environment")
      .def(py::init<const std::string&, const std::string&>(), py::arg("environment_yaml"),
           py::arg("vehicle"))
      .def_property_readonly("num_envs", &Environment::num_envs)
      .def_property_readonly("obs_size", &Environment::obs_size)
      .def_property_readonly("action_size", &Environment::action_size)
      .def_property_readonly("action_mode", &Environment::action_mode)
      .def_property_readonly("candidates", &Environment::candidates)
      .def_property_readonly("total_steps", &Environment::total_steps)
      .def("describe", &Environment::describe)
      .def("ctbr_scales", &Environment::ctbr_scales)
      .def("reset", &Environment::Reset, py::arg("seed") = py::none(),
           py::call_guard<py::gil_scoped_release>())
      .def("step",
           [](Environment& e, py::array_t<float, py::array::c_style | py::array::forcecast> a) {
             const float* data = dodge::Checked(a, e.rows(), static_cast<size_t>(e.action_size()),
                                                "actions", "", true);
             py::gil_scoped_release release;
             e.Step(data);
           })
      .def("step_commands",
           [](Environment& e, py::array_t<double, py::array::c_style | py::array::forcecast> c) {
             const double* data = dodge::Checked(
                 c, e.rows(), 4, "commands", " (collective thrust m/s^2, body rates rad/s)", false);
             py::gil_scoped_release release;
             e.StepCommands(data);
           })
      .def("states",
           Buffer(
               [](const VecEnv& v) -> auto& { return v.states(); }, false, VecEnv::kStateValues))
      .def("scenario_names", [](const Environment& e) { return e.env().scenario_names(); })
      .def("observations", Buffer(
                               [](const VecEnv& v) -> auto& { return v.observations(); }, true))
      .def("final_observations",
           Buffer(
               [](const VecEnv& v) -> auto& { return v.truncated_obs(); }, true))
      .def("rewards", Buffer([](const VecEnv& v) -> auto& { return v.rewards(); }))
      .def("terminated", Buffer([](const VecEnv& v) -> auto& { return v.terminated(); }))
      .def("truncated", Buffer([](const VecEnv& v) -> auto& { return v.truncated(); }))
      .def("end_codes", Buffer([](const VecEnv& v) -> auto& { return v.end_codes(); }))
      .def("successes", Buffer([](const VecEnv& v) -> auto& { return v.successes(); }))
      .def("progress", Buffer([](const VecEnv& v) -> auto& { return v.progress(); }))
      .def("contact_objects", [](const Environment& e) { return e.env().contact_objects(); })
      .def("expert_actions", [](Environment& e, const std::string& name) {
        const std::vector<float>* labels = nullptr;
        {
          py::gil_scoped_release release;
          labels = &e.ExpertActions(name);
        }
        py::array_t<float> out(
            {static_cast<py::ssize_t>(e.num_envs()), static_cast<py::ssize_t>(e.action_size())});
        std::copy(labels->begin(), labels->end(), out.mutable_data());
        return out;
      });
}
