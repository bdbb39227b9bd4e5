/**
 * @file monte_carlo.h
 * @brief Monte Carlo execution of a planned navigation (paper §V, Figs. BSP and
 *        BSP2: "traces of the robot's true state for 25 simulations, the initial
 *        state sampled from the known initial belief"; corridor: PETLON cost
 *        collides in 80% of the runs, MPTP cost in 8%). ROS-free.
 *
 * One run:
 *  1. the true start pose is drawn from the initial belief N(μ0, Σ0);
 *  2. every control tick (dt) the core's PathFollower steers on the EKF
 *     ESTIMATE along the leg's waypoints; its (v, ω) is integrated over dt into
 *     an odometry increment u = (ω·dt/2, v·dt, ω·dt/2) (rotate, translate,
 *     rotate: the paper's control form);
 *  3. the TRUE pose moves by u perturbed with the paper's control noise W(u)
 *     (MotionModel, α1..α4). Two noise correlations (NoiseCorrelation):
 *     kPerEdge (default) draws one standard normal per control component per
 *     path edge (waypoint segment) and scales it by sqrt(diag W(u)) of each
 *     increment, so each increment has exactly the α model's variance and an
 *     edge's total error has the variance the planner's single per-edge
 *     prediction assumes (W grows with δ², so independent increments would
 *     shrink an edge's noise by the number of ticks); kPerIncrement is
 *     MotionModel::sample per tick (Thrun's sample_motion_model_odometry).
 *     With a heading-rate bias in the model (MotionNoise::heading_bias_stddev
 *     sigma_b > 0) each run draws one b ~ N(0, sigma_b^2), constant over the
 *     run as a gyro's residual bias is over a power-up: the truth turns by
 *     b dt less than the odometry's u every tick;
 *  4. the estimate is predicted through u with the EKF (paper eq:predict); for
 *     kPerEdge the process noise of an increment is V·W(u)·Vᵀ·(2S+ℓ)/ℓ, where ℓ
 *     is the increment's size |δrot1|+|δtrans|+|δrot2| and S the size already
 *     driven on the edge, so the predicted variance grows as the truth's does
 *     (∝ S²) and matches it at every edge's end; the bias is taken as the
 *     planner's Ekf takes it (MotionModel::biasNoise: drawn anew per edge, not
 *     a state), the heading variance growing by sigma_b^2 ((tau + dt)^2 -
 *     tau^2) per tick at time tau into the edge. The truth's bias lasts the
 *     whole run, so what this approximation misses shows as collisions and
 *     NEES here;
 *  5. every observation_period seconds, each landmark detectable from the TRUE
 *     pose (same rules as the planner: per-tag range, field of view, viewing
 *     angle, line of sight — motion::BeliefPropagator::canObserve) gives a
 *     measurement ObservationModel::simulate(true pose) and an EKF update;
 *  6. a collision is the true robot's disc touching a wall, the map border or
 *     a closed automatic door (world::World::isPointFree with the robot radius;
 *     the doors the plan opens are open). A run stops at its first collision.
 * Every run is seeded by (options.seed, run index): reproducible.
 */
#ifndef MPTP_EXECUTION_MONTE_CARLO_H
#define MPTP_EXECUTION_MONTE_CARLO_H

#include <Eigen/Core>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "mptp/belief/ekf.h"
#include "mptp/belief/params.h"
#include "mptp/common/status.h"
#include "mptp/execution/path_follower.h"
#include "mptp/motion/belief_prm.h"
#include "mptp/task/temporal_planner.h"
#include "mptp/world/world.h"

namespace mptp {
namespace execution {

/// @brief How the true motion noise is correlated over the ticks of one edge.
enum class NoiseCorrelation {
  kPerEdge,       ///< one draw per path edge, scaled per tick (matches the planner's per-edge W)
  kPerIncrement,  ///< an independent MotionModel::sample per tick
};
/// @brief "per_edge", "per_increment".
const char* noiseCorrelationName(NoiseCorrelation c);
/// @brief Inverse of noiseCorrelationName; kInputError otherwise.
Result<NoiseCorrelation> parseNoiseCorrelation(const std::string& name);

/// @brief Monte Carlo parameters.
struct MonteCarloOptions {
  int runs = 25;                       ///< paper: 25
  std::uint64_t seed = 1;              ///< base seed; run i uses a hash of (seed, i)
  double dt = 0.1;                     ///< control period [s]
  double observation_period = 0.5;     ///< time between camera updates [s] (>= dt)
  double leg_timeout = 600.0;          ///< a leg not finished after this is a failure [s]
  NoiseCorrelation correlation = NoiseCorrelation::kPerEdge;
  bool sample_start = true;            ///< draw the true start from the initial belief
  bool motion_noise = true;            ///< perturb the true motion (false: truth moves by u)
  bool observation_noise = true;       ///< noisy measurements (false: z = h(true pose))
  bool stop_on_collision = true;       ///< end a run at its first collision
  int trace_every = 5;                 ///< record every k-th tick of the traces (>= 1)
  PathFollowerOptions follower;        ///< the follower's parameters (robot_radius is the world's)
};

/// @brief Checks ranges; kInputError on the first bad value.
Status validateMonteCarloOptions(const MonteCarloOptions& options);

/// @brief One leg of a plan: the waypoints of one navigation action.
struct PlanLeg {
  std::string action;                     ///< e.g. "goto_region"
  std::vector<std::string> args;          ///< the action's arguments
  std::string target;                     ///< the region or door reached (last argument)
  std::vector<Eigen::Vector3d> waypoints; ///< x, y, theta; waypoints[0] = where the leg starts
  std::vector<Eigen::Matrix3d> covariances;  ///< planned Σ at every waypoint (may be empty)
  double cost = 0.0;                      ///< the step's cost in the plan
};

/// @brief What a run executes: the legs in order, the start belief, the open doors.
struct ExecutionScenario {
  std::string name;                       ///< e.g. "office_s_c3/petlon"
  belief::Belief start;                   ///< initial belief (truth is sampled from it)
  std::vector<PlanLeg> legs;              ///< navigation legs (empty legs are skipped)
  std::set<std::string> open_doors;       ///< automatic doors open during execution
};

/// @brief A parsed plan JSON (mptp_plan --json): every step, navigation or not.
struct PlanFile {
  std::string status;
  double cost = 0.0;
  std::vector<PlanLeg> steps;             ///< all steps; waypoints empty for non-motion steps
};

/**
 * @brief Reads the plan JSON written by `mptp_plan --json` (steps[] with action,
 *        arguments, cost and motion_plan[] of x, y, theta, covariance[9]).
 *        kNotFound for a missing file, kInputError for a malformed one.
 */
Result<PlanFile> loadPlanJson(const std::string& path);

/// @brief True for the navigation actions of the paper's A_s (goto_region,
///        goto_lift, goto_room, goto_door, goto_room_via_door).
bool isNavigationAction(const std::string& action);

/// @brief A planner's result as a plan file: every step with its cost, and the
///        motion plan's poses and covariances as waypoints.
PlanFile planFileFromResult(const task::PlanResult& result);

/**
 * @brief The scenario of a plan: its navigation steps with waypoints as legs,
 *        the world's start belief, and the doors its goto_door steps open.
 */
ExecutionScenario scenarioFromPlan(const PlanFile& plan, const world::World& world, const std::string& name);

/// @brief The region or door a navigation step reaches (what the belief_prm
///        attachment queries): the last argument, except goto_room_via_door
///        (?from ?to ?d), which reaches ?to.
std::string navigationTarget(const std::string& action, const std::vector<std::string>& args);

/**
 * @brief Replays the navigation steps of a plan leg by leg through the
 *        belief-PRM under `mode`, from its initial context: each step is
 *        gotoDoor (goto_door) or gotoRegion (the others) from the previous
 *        answer's successor context, exactly the query the belief_prm
 *        attachment makes (paper §V-C: the Euclidean plan given to the motion
 *        planner to compute its uncertainty cost). Non-navigation steps are
 *        skipped. Errors of a query are returned; an infeasible leg is an answer.
 */
Result<std::vector<motion::MotionAnswer>> replayPlan(motion::BeliefPrm& prm, const std::vector<PlanLeg>& steps,
                                                     motion::CostMode mode);

/// @brief A plan leg from a motion answer (its path's poses and covariances).
PlanLeg legFromAnswer(const motion::MotionAnswer& answer, const std::string& action);

/// @brief A state of a run at one tick.
struct TraceSample {
  double t = 0.0;                         ///< [s]
  Eigen::Vector3d truth{0, 0, 0};
  Eigen::Vector3d estimate{0, 0, 0};
};

/// @brief Result of one run.
struct RunResult {
  int run = 0;
  std::uint64_t seed = 0;                 ///< the run's own seed
  bool collided = false;
  double collision_time = -1.0;           ///< [s], -1 if none
  Eigen::Vector2d collision_point{0, 0};
  int collision_leg = -1;
  bool completed = false;                 ///< every leg's follower reached its goal
  std::string failure;                    ///< "" or why it did not complete
  double duration = 0.0;                  ///< simulated time [s]
  Eigen::Vector3d final_truth{0, 0, 0};
  belief::Belief final_estimate;
  Eigen::Vector3d final_goal{0, 0, 0};    ///< last waypoint of the last leg
  double final_position_error = 0.0;      ///< |truth − estimate| in x, y at the end [m]
  double final_goal_error = 0.0;          ///< |truth − final goal| in x, y [m]
  double mean_nees = 0.0;                 ///< NEES averaged over the run's ticks
  double final_nees = 0.0;
  long ticks = 0, observations = 0;
  std::vector<TraceSample> trace;         ///< every trace_every-th tick (and the last)
};

/// @brief Aggregate over the runs of one scenario.
struct MonteCarloSummary {
  std::string scenario;
  int runs = 0;
  int collisions = 0;
  int completed = 0;
  double collision_rate = 0.0;            ///< collisions / runs
  double mean_final_position_error = 0.0; ///< [m]
  double mean_final_goal_error = 0.0;     ///< [m]
  double mean_nees = 0.0;                 ///< mean over runs of each run's mean NEES (3-dof: ~3 if consistent)
  double mean_final_trace = 0.0;          ///< mean tr(Σ) of the final estimates
  std::vector<RunResult> results;
};

/// @brief Runs the Monte Carlo executions of scenarios on one world.
class MonteCarlo {
 public:
  /// Keeps a reference to `world`: it must outlive this object.
  MonteCarlo(const world::World& world, const belief::BeliefParams& params, MonteCarloOptions options);

  /// @brief One run (index `run`), seeded by (options.seed, run).
  Result<RunResult> run(const ExecutionScenario& scenario, int run) const;
  /// @brief options.runs runs and their summary.
  Result<MonteCarloSummary> runAll(const ExecutionScenario& scenario) const;

  /// @brief Whether the true robot at `p` collides (doors in `open_doors` open).
  bool collides(const Eigen::Vector2d& p, const std::set<std::string>& open_doors) const;
  const MonteCarloOptions& options() const { return options_; }

 private:
  const world::World& world_;
  belief::BeliefParams params_;
  MonteCarloOptions options_;
};

/// @brief The seed of run `run` under base seed `seed` (splitmix64 of both).
std::uint64_t runSeed(std::uint64_t seed, int run);

}  // namespace execution
}  // namespace mptp

#endif  // MPTP_EXECUTION_MONTE_CARLO_H
