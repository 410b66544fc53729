// The C++ core's answers for seeded random states, for the Rust crate's tests to compare with
// bit for bit (rust/subtask/tests/against_cpp.rs). Each line is a tag and doubles as the hex of
// their bits (exact, and trivial to parse without a crate):
//   model  q[n] p_BE[3] J_BE[6 n] M[n n]                      (20 states)
//   SUBTASK q[n] qd[n] x_d[3] xd_d[3] xdd_d[3] tau[n]         (100 states per subtask)
//   SUBTASK/exact ...                                        (the same with the exact law)
//   pose q[n] qd[n] x_d[3] xd_d[6] xdd_d[6] R_d[4: w x y z] tau[n] e[6]
//                                                            (100 states, manipulability)
//   config q[n] qd[n] x_d[3] xd_d[3] xdd_d[3] tau[n]          (100 states, the controller of
//                                                            configs/paper_sim1.json with kSets)
// usage: subtask_reference URDF
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "subtask/runtime/run_config.hpp"
#include "subtask/subtask_controller.hpp"
#include "subtask/urdf_loader.hpp"
#include "../test_support.hpp"

namespace {

using namespace subtask;

void put(const double* v, long count) {
  for (long i = 0; i < count; ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, v + i, sizeof bits);
    std::printf(" %016" PRIx64, bits);
  }
}

template <typename Matrix>
void put_row_major(const Matrix& m) {
  for (int r = 0; r < m.rows(); ++r) {
    for (int c = 0; c < m.cols(); ++c) put(&m.coeffRef(r, c), 1);
  }
}

// The settings a config's controller has beyond subtask_controller_params (the Rust test builds
// its controller with the same).
const std::vector<std::string> kSets{"controller.subtask=joint_limits", "controller.joint_limit_gain=3",
                                     "controller.sigma_threshold=0.3",  "controller.lambda_max=0.05",
                                     "controller.K_N=[10,20,30,40,50,60,70]", "robot.tool_offset=[0,0,0.12]"};

// One "TAG q qd x_d xd_d xdd_d tau" line per state of `random`.
void put_position_task(const char* tag, SubtaskController& controller, const RobotModel& model, test::RandomStates& random) {
  Kinematics kin;
  for (int s = 0; s < 100; ++s) {
    const VectorN q = random.q(), qd = random.qd();
    update_kinematics(model, q, kin);
    const Vector3 x_d = kin.p_BE + 0.01 * Vector3(qd[0], qd[1], qd[2]), xd_d(0.1, -0.05, 0.02), xdd_d(0.0, 0.3, -0.2);
    VectorN tau;
    ControllerStatus status;
    controller.update(q, qd, TaskSetpoint{x_d, xd_d, xdd_d}, tau, status);
    std::printf("%s", tag);
    for (const auto* v : {&q, &qd}) put(v->data(), v->size());
    for (const auto* v : {&x_d, &xd_d, &xdd_d}) put(v->data(), 3);
    put(tau.data(), tau.size());
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: subtask_reference URDF\n");
    return 2;
  }
  const RobotModel model = load_urdf(argv[1]);
  test::RandomStates random(model, 23);
  Kinematics kin;
  Dynamics dyn;
  MatrixN M;
  for (int s = 0; s < 20; ++s) {
    const VectorN q = random.q();
    update_kinematics(model, q, kin);
    dyn.update(model, kin);
    dyn.mass_matrix(kin, M);
    std::printf("model");
    put(q.data(), q.size());
    put(kin.p_BE.data(), 3);
    put_row_major(kin.J_BE);
    put_row_major(M);
    std::printf("\n");
  }
  for (const std::string name : {"none", "min_motion", "manipulability", "min_motion/exact", "manipulability/exact"}) {
    ControllerParams params;  // the paper's gains, as subtask_controller_params_default()
    params.K_N = VectorN::Constant(model.dof, kPaperNullSpaceGain);
    const std::size_t slash = name.find('/');
    if (slash != std::string::npos) params.null_space_law = NullSpaceLaw::exact;
    SubtaskController controller(model, params, make_subtask(name.substr(0, slash), SubtaskGains{}));
    put_position_task(name.c_str(), controller, model, random);
  }
  ControllerParams pose;
  pose.task = Task::pose;
  SubtaskController controller(model, pose, make_subtask("manipulability", SubtaskGains{}));
  for (int s = 0; s < 100; ++s) {
    const VectorN q = random.q(), qd = random.qd();
    update_kinematics(model, q, kin);
    TaskSetpoint sp{kin.p_BE + 0.01 * Vector3(qd[0], qd[1], qd[2]), VectorM(6), VectorM(6),
                    Eigen::Quaterniond(kin.R_BE) * Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * qd[3], Vector3(qd[4], qd[5], qd[6]).normalized()))};
    sp.xd << 0.1, -0.05, 0.02, 0.2, 0.0, -0.1;
    sp.xdd << 0.0, 0.3, -0.2, 0.0, 0.4, 0.1;
    VectorN tau;
    ControllerStatus status;
    controller.update(q, qd, sp, tau, status);
    const Eigen::Vector4d R_d = wxyz(sp.orientation);
    std::printf("pose");
    for (const auto* v : {&q, &qd}) put(v->data(), v->size());
    put(sp.x.data(), 3);
    put(sp.xd.data(), 6);
    put(sp.xdd.data(), 6);
    put(R_d.data(), 4);
    put(tau.data(), tau.size());
    put(status.e.data(), 6);
    std::printf("\n");
  }
  const runtime::RunConfig config = runtime::load_run_config(SUBTASK_SOURCE_DIR "/configs/paper_sim1.json", kSets);
  const runtime::ControllerConfig& c = config.controller;
  SubtaskController from_config(config.model, c.params, make_subtask(c.subtask, c.gains));
  put_position_task("config", from_config, config.model, random);
  return 0;
}
