#include "macromd/setup/step_operations.hpp"

#include <fmt/format.h>

#include "macromd/analysis/damage_tracking.hpp"
#include "macromd/analysis/tool_books.hpp"
#include "macromd/core/error.hpp"
#include "macromd/integrate/explosion.hpp"
#include "macromd/integrate/langevin.hpp"
#include "macromd/integrate/velocity_rescale.hpp"
#include "macromd/integrate/wall_motion.hpp"
#include "macromd/io/trajectory_columns.hpp"

namespace macromd {
namespace {

template <int D>
using OperationPtr = std::unique_ptr<StepOperation<D>>;

std::vector<char> tools_move_per_stage(const Scenario& scenario) {
  std::vector<char> moving;
  for (const StageSection& stage : scenario.stages) moving.push_back(stage.tools_move);
  return moving;
}

// [[stage]] tools_move: the books of kinematic and fixed groups, always kept (StepInfo::tools).
template <int D>
OperationPtr<D> make_tool_books(const Scenario& scenario, Model<D>& /*model*/) {
  return std::make_unique<ToolBooks<D>>(tools_move_per_stage(scenario));
}

// [[wall]]: walls move (if they have a velocity) and keep their books.
template <int D>
OperationPtr<D> make_wall_motion(const Scenario& scenario, Model<D>& model) {
  if (model.system.walls.empty()) return nullptr;
  return std::make_unique<WallMotion<D>>(tools_move_per_stage(scenario));
}

// [[stage]] thermostat = { temperature, every, bodies } (type "rescale").
template <int D>
OperationPtr<D> make_velocity_rescale(const Scenario& scenario, Model<D>& model) {
  std::vector<RescaleSettings> stages;
  bool used = false;
  for (const StageSection& stage : scenario.stages) {
    stages.push_back({stage.thermostat_temperature, stage.thermostat_every,
                      thermostat_groups(model.system, stage)});
    used = used || stage.thermostat_every > 0;
  }
  if (!used) return nullptr;
  return std::make_unique<VelocityRescale<D>>(std::move(stages));
}

// [[stage]] thermostat = { type = "langevin", temperature, damping }.
template <int D>
OperationPtr<D> make_langevin(const Scenario& scenario, Model<D>& /*model*/) {
  std::vector<LangevinSettings> stages;
  bool used = false;
  for (const StageSection& stage : scenario.stages) {
    const bool langevin = stage.thermostat_type == "langevin";
    stages.push_back({stage.thermostat_temperature, langevin ? stage.thermostat_damping : 0.0});
    used = used || langevin;
  }
  if (!used) return nullptr;
  return std::make_unique<LangevinThermostat<D>>(std::move(stages));
}

// [[explosion]]: built and checked with the model.
template <int D>
OperationPtr<D> make_explosions(const Scenario& /*scenario*/, Model<D>& model) {
  if (model.explosions.empty()) return nullptr;
  return std::make_unique<Explosions<D>>(std::move(model.explosions));
}

// Contacts, when an output needs them: a trajectory column coordination or damage, an image
// coloured by one, or [output] fragments. A contact distance the box cannot hold is an
// InputError at output.contact_distance.
template <int D>
OperationPtr<D> make_damage_tracking(const Scenario& scenario, Model<D>& model) {
  const OutputSection& out = scenario.output;
  bool wanted = out.fragments;
  for (const OutputSpec& spec : out.trajectories)
    wanted = wanted || needs_contacts(parse_trajectory_columns(spec.columns, spec.origin));
  for (const OutputSpec& spec : out.images)
    wanted = wanted || (!spec.columns.empty() && (spec.columns.front() == "coordination" ||
                                                  spec.columns.front() == "damage"));
  if (!wanted) return nullptr;
  try {
    validate_contact_distance(model.system.box, model.system.pairs, out.contact_distance);
  } catch (const InputError& e) {
    throw InputError(fmt::format("output.contact_distance: {}", e.what()),
                     out.origin.of("contact_distance"), e.hint());
  }
  return std::make_unique<DamageTracking<D>>(out.contact_distance, out.fragments);
}

// The registry: one line per operation, in the order their hooks run.
template <int D>
using OperationFactory = OperationPtr<D> (*)(const Scenario&, Model<D>&);
template <int D>
constexpr OperationFactory<D> kOperationFactories[] = {
    &make_tool_books<D>, &make_wall_motion<D>, &make_velocity_rescale<D>,
    &make_langevin<D>,   &make_explosions<D>,  &make_damage_tracking<D>,
};

}  // namespace

template <int D>
std::vector<std::unique_ptr<StepOperation<D>>> make_step_operations(const Scenario& scenario,
                                                                    Model<D>& model) {
  std::vector<std::unique_ptr<StepOperation<D>>> operations;
  for (const OperationFactory<D> make : kOperationFactories<D>)
    if (auto op = make(scenario, model)) operations.push_back(std::move(op));
  return operations;
}

template <int D>
Simulation<D> make_simulation(Model<D> model, const Scenario& scenario) {
  auto operations = make_step_operations(scenario, model);
  Simulation<D> sim(std::move(model.system), std::move(model.forces), model.settings);
  for (auto& op : operations) sim.add_operation(std::move(op));
  return sim;
}

template std::vector<std::unique_ptr<StepOperation<2>>> make_step_operations<2>(const Scenario&,
                                                                                Model<2>&);
template std::vector<std::unique_ptr<StepOperation<3>>> make_step_operations<3>(const Scenario&,
                                                                                Model<3>&);
template Simulation<2> make_simulation<2>(Model<2>, const Scenario&);
template Simulation<3> make_simulation<3>(Model<3>, const Scenario&);

}  // namespace macromd
