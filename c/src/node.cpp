// subtask_node_*: a run's DDS topics for a node written in C or Rust, through the same layer as
// the C++ nodes (subtask::dds): profiles, per-topic QoS, session, start handshake.
#include <optional>

#include "boundary.hpp"
#include "controller.hpp"
#include "setpoint.hpp"
#include "subtask/dds/convert.hpp"
#include "subtask/dds/handshake.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/runtime/run_config.hpp"

// Short names, not `dds` and `msg`: Fast DDS declares namespaces of those names.
namespace sdds = subtask::dds;
namespace smsg = subtask::msg;

template <typename Msg, typename PubSub>
using In = std::optional<sdds::Reader<Msg, PubSub>>;
template <typename Msg, typename PubSub>
using Out = std::optional<sdds::Writer<Msg, PubSub>>;

struct subtask_node {
  subtask::runtime::RunConfig config;
  sdds::Role role;
  std::optional<sdds::Participant> participant;
  In<smsg::JointState, smsg::JointStatePubSubType> states;
  In<smsg::TaskSetpoint, smsg::TaskSetpointPubSubType> setpoints;
  In<smsg::JointTorque, smsg::JointTorquePubSubType> torques;
  Out<smsg::JointState, smsg::JointStatePubSubType> states_out;
  Out<smsg::TaskSetpoint, smsg::TaskSetpointPubSubType> setpoints_out;
  Out<smsg::JointTorque, smsg::JointTorquePubSubType> torques_out;
  Out<smsg::ControllerStatus, smsg::ControllerStatusPubSubType> controller_status_out;
  Out<smsg::PlantStatus, smsg::PlantStatusPubSubType> plant_status_out;
  std::optional<sdds::Handshake> handshake;
};

using subtask::c_abi::fail;
using subtask::c_abi::guarded;
using subtask::c_abi::load_config;
using subtask::c_abi::null_argument;

namespace {

std::optional<sdds::Role> role_named(const std::string& name) {
  if (name == "plant_node") return sdds::Role::plant;
  if (name == "controller_node") return sdds::Role::controller;
  if (name == "trajectory_node") return sdds::Role::trajectory;
  return std::nullopt;
}

sdds::Clock::time_point after(double seconds) {
  return sdds::Clock::now() + std::chrono::duration_cast<sdds::Clock::duration>(std::chrono::duration<double>(seconds));
}

// SUBTASK_E_TIMEOUT or SUBTASK_E_STOPPED for a wait that did not succeed, naming `what`.
int wait_failed(sdds::Wait w, const char* function, const std::string& what) {
  if (w == sdds::Wait::stopped) return fail(SUBTASK_E_STOPPED, std::string(function) + ": stopped");
  return fail(SUBTASK_E_TIMEOUT, std::string(function) + ": timed out waiting for " + what);
}

// SUBTASK_OK if the node's role has the endpoint `member` (an optional of subtask_node).
template <typename Endpoint>
int require(const subtask_node* node, Endpoint subtask_node::*member, const char* function, const char* what) {
  if (!node) return null_argument(function, "node");
  if (!(node->*member)) return fail(SUBTASK_E_ARGUMENT, std::string(function) + ": a " + what + " is not this node's role");
  return SUBTASK_OK;
}

template <typename Reader, typename Msg>
int take(Reader& reader, double timeout_s, Msg& out, const char* function, const char* topic) {
  const sdds::Wait w = reader.take(out, after(timeout_s));
  return w == sdds::Wait::ok ? SUBTASK_OK : wait_failed(w, function, std::string("a ") + topic);
}

template <typename Writer, typename Msg>
int write(Writer& writer, Msg& sample, const char* function, const char* topic) {
  if (writer.write(sample)) return SUBTASK_OK;
  return fail(SUBTASK_E_TIMEOUT, std::string(function) + ": could not publish " + topic +
                                     " within dds.peer_timeout (a reader is not taking)");
}

template <typename V>
void copy_out(const V& from, double* to) {
  std::copy(from.begin(), from.end(), to);
}

}  // namespace

extern "C" {

int subtask_node_open(const char* config_path, const char* session, const char* const* overrides, int count,
                      const char* role, subtask_node** out) {
  constexpr const char* f = "subtask_node_open";
  if (!role) return null_argument(f, "role");
  if (!out) return null_argument(f, "out");
  *out = nullptr;
  const std::optional<sdds::Role> r = role_named(role);
  if (!r) {
    return fail(SUBTASK_E_ARGUMENT, std::string(f) + ": unknown role '" + role +
                                        "' (roles: plant_node, controller_node, trajectory_node)");
  }
  return guarded(f, [&]() -> int {
    auto node = std::make_unique<subtask_node>();
    if (const int code = load_config(f, config_path, overrides, count, node->config); code != SUBTASK_OK) return code;
    if (session) {
      const std::string problem = subtask::dds::session_problem(session, node->config.dds.ros2);
      if (!problem.empty()) return fail(SUBTASK_E_ARGUMENT, std::string(f) + ": session " + problem);
      node->config.dds.session = session;
    }
    node->role = *r;
    const subtask::dds::DdsConfig& c = node->config.dds;
    node->participant.emplace(c, role);
    sdds::Participant& p = *node->participant;
    // The role's QoS (topics.hpp); the readers are reliable, as the caller's loop does not
    // repair a lost sample.
    const std::string as = sdds::role_name(*r);
    const auto reader = [&](auto& endpoint, const char* topic) {
      endpoint.emplace(p, topic, sdds::role_reader_qos(topic, as, c, false));
    };
    const auto writer = [&](auto& endpoint, const char* topic) {
      endpoint.emplace(p, topic, sdds::role_writer_qos(topic, as, node->config.mode, c));
    };
    if (*r == sdds::Role::plant) {
      reader(node->torques, sdds::topic::kJointTorque);
      writer(node->states_out, sdds::topic::kJointState);
      writer(node->plant_status_out, sdds::topic::kPlantStatus);
    } else {
      reader(node->states, sdds::topic::kJointState);
    }
    if (*r == sdds::Role::controller) {
      reader(node->setpoints, sdds::topic::kTaskSetpoint);
      writer(node->torques_out, sdds::topic::kJointTorque);
      writer(node->controller_status_out, sdds::topic::kControllerStatus);
    }
    if (*r == sdds::Role::trajectory) writer(node->setpoints_out, sdds::topic::kTaskSetpoint);
    node->handshake.emplace(p, node->config, *r);
    *out = node.release();
    return SUBTASK_OK;
  });
}

int subtask_node_start(subtask_node* node) {
  constexpr const char* f = "subtask_node_start";
  if (!node) return null_argument(f, "node");
  return guarded(f, [&]() -> int {
    const subtask::dds::DdsConfig& c = node->config.dds;
    const auto deadline = sdds::peer_deadline(c);
    // Every step endpoint matched from this side before the announcement (topics.hpp), in
    // turn: a reader by its one publisher, a writer by step_subscribers().
    sdds::Wait w = sdds::Wait::ok;
    std::string missing;
    const auto wait = [&](auto& endpoint, const char* topic, int count) {
      if (!endpoint || w != sdds::Wait::ok) return;
      w = endpoint->wait_matched(count, deadline);
      if (w != sdds::Wait::ok) missing = topic;
    };
    wait(node->states, sdds::topic::kJointState, 1);
    wait(node->setpoints, sdds::topic::kTaskSetpoint, 1);
    wait(node->torques, sdds::topic::kJointTorque, 1);
    const auto subscribers = [&](const char* topic) { return sdds::step_subscribers(topic, c); };
    wait(node->states_out, sdds::topic::kJointState, subscribers(sdds::topic::kJointState));
    wait(node->setpoints_out, sdds::topic::kTaskSetpoint, subscribers(sdds::topic::kTaskSetpoint));
    wait(node->torques_out, sdds::topic::kJointTorque, subscribers(sdds::topic::kJointTorque));
    wait(node->controller_status_out, sdds::topic::kControllerStatus, subscribers(sdds::topic::kControllerStatus));
    wait(node->plant_status_out, sdds::topic::kPlantStatus, subscribers(sdds::topic::kPlantStatus));
    if (w != sdds::Wait::ok) return wait_failed(w, f, "the peers of its " + missing + " (dds.peer_timeout)");
    try {
      if (!node->handshake->start()) return fail(SUBTASK_E_STOPPED, std::string(f) + ": stopped");
    } catch (const sdds::NodeError& e) {
      return fail(SUBTASK_E_FAILED, std::string(f) + ": " + e.what());
    }
    return SUBTASK_OK;
  });
}

int subtask_node_run_info(const subtask_node* node, subtask_run_info* info) {
  constexpr const char* f = "subtask_node_run_info";
  if (!node) return null_argument(f, "node");
  if (!info) return null_argument(f, "info");
  subtask::c_abi::write_run_info(node->config, *info);
  return SUBTASK_OK;
}

int subtask_node_controller(const subtask_node* node, subtask_controller** out) {
  constexpr const char* f = "subtask_node_controller";
  if (!node) return null_argument(f, "node");
  if (!out) return null_argument(f, "out");
  *out = nullptr;
  return guarded(f, [&]() -> int {
    *out = new subtask_controller(node->config);
    return SUBTASK_OK;
  });
}

int subtask_node_take_joint_state(subtask_node* node, double timeout_s, subtask_joint_state* out) {
  constexpr const char* f = "subtask_node_take_joint_state";
  if (const int code = require(node, &subtask_node::states, f, "joint_state reader"); code != SUBTASK_OK) return code;
  if (!out) return null_argument(f, "out");
  return guarded(f, [&]() -> int {
    smsg::JointState m;
    if (const int code = take(*node->states, timeout_s, m, f, "joint_state"); code != SUBTASK_OK) return code;
    if (m.q().size() > SUBTASK_MAX_JOINTS || m.qd().size() != m.q().size()) {
      return fail(SUBTASK_E_FAILED, std::string(f) + ": a malformed joint_state (" + std::to_string(m.q().size()) + " q, " +
                                        std::to_string(m.qd().size()) + " qd)");
    }
    out->k = m.k();
    out->t = m.t();
    out->last = m.last() ? 1 : 0;
    out->n = static_cast<int>(m.q().size());
    copy_out(m.q(), out->q);
    copy_out(m.qd(), out->qd);
    return SUBTASK_OK;
  });
}

int subtask_node_take_task_setpoint(subtask_node* node, double timeout_s, subtask_task_setpoint* out) {
  constexpr const char* f = "subtask_node_take_task_setpoint";
  if (const int code = require(node, &subtask_node::setpoints, f, "task_setpoint reader"); code != SUBTASK_OK) return code;
  if (!out) return null_argument(f, "out");
  return guarded(f, [&]() -> int {
    smsg::TaskSetpoint m;
    if (const int code = take(*node->setpoints, timeout_s, m, f, "task_setpoint"); code != SUBTASK_OK) return code;
    const bool pose = m.xd().size() == 6 && m.xdd().size() == 6 && m.orientation().size() == 4;
    if (m.x().size() != 3 || !(pose || (m.xd().size() == 3 && m.xdd().size() == 3))) {
      return fail(SUBTASK_E_FAILED, std::string(f) + ": a malformed task_setpoint (" + std::to_string(m.x().size()) +
                                        " x, " + std::to_string(m.xd().size()) + " xd, " + std::to_string(m.xdd().size()) +
                                        " xdd, " + std::to_string(m.orientation().size()) + " orientation)");
    }
    const subtask::runtime::Setpoint s = sdds::from_msg(m);
    subtask::c_abi::write_setpoint(s.k, s.t, s.value, *out);
    return SUBTASK_OK;
  });
}

int subtask_node_take_joint_torque(subtask_node* node, double timeout_s, subtask_joint_torque* out) {
  constexpr const char* f = "subtask_node_take_joint_torque";
  if (const int code = require(node, &subtask_node::torques, f, "joint_torque reader"); code != SUBTASK_OK) return code;
  if (!out) return null_argument(f, "out");
  return guarded(f, [&]() -> int {
    smsg::JointTorque m;
    if (const int code = take(*node->torques, timeout_s, m, f, "joint_torque"); code != SUBTASK_OK) return code;
    if (m.tau().size() > SUBTASK_MAX_JOINTS) return fail(SUBTASK_E_FAILED, std::string(f) + ": a malformed joint_torque");
    out->k = m.k();
    out->t = m.t();
    out->n = static_cast<int>(m.tau().size());
    copy_out(m.tau(), out->tau);
    return SUBTASK_OK;
  });
}

int subtask_node_write_joint_state(subtask_node* node, const subtask_joint_state* s) {
  constexpr const char* f = "subtask_node_write_joint_state";
  if (const int code = require(node, &subtask_node::states_out, f, "joint_state writer"); code != SUBTASK_OK) return code;
  if (!s) return null_argument(f, "state");
  if (s->n != node->config.model.dof) return fail(SUBTASK_E_ARGUMENT, std::string(f) + ": n is not the model's dof");
  return guarded(f, [&]() -> int {
    smsg::JointState m;
    m.k(s->k);
    m.t(s->t);
    m.last(s->last != 0);
    m.q(std::vector<double>(s->q, s->q + s->n));
    m.qd(std::vector<double>(s->qd, s->qd + s->n));
    return write(*node->states_out, m, f, "joint_state");
  });
}

int subtask_node_write_task_setpoint(subtask_node* node, const subtask_task_setpoint* s) {
  constexpr const char* f = "subtask_node_write_task_setpoint";
  if (const int code = require(node, &subtask_node::setpoints_out, f, "task_setpoint writer"); code != SUBTASK_OK) return code;
  if (!s) return null_argument(f, "setpoint");
  // The run's task decides the rows (a pose run's setpoints need the pose part).
  subtask::runtime::Setpoint sp{s->k, s->t, {}};
  if (const int code = subtask::c_abi::read_setpoint(*s, node->config.controller.params.task, sp.value, f); code != SUBTASK_OK) {
    return code;
  }
  return guarded(f, [&]() -> int {
    smsg::TaskSetpoint m = sdds::to_msg(sp);
    return write(*node->setpoints_out, m, f, "task_setpoint");
  });
}

int subtask_node_write_joint_torque(subtask_node* node, const subtask_joint_torque* torque) {
  constexpr const char* f = "subtask_node_write_joint_torque";
  if (const int code = require(node, &subtask_node::torques_out, f, "joint_torque writer"); code != SUBTASK_OK) return code;
  if (!torque) return null_argument(f, "torque");
  if (torque->n != node->config.model.dof) return fail(SUBTASK_E_ARGUMENT, std::string(f) + ": n is not the model's dof");
  return guarded(f, [&]() -> int {
    smsg::JointTorque m;
    m.k(torque->k);
    m.t(torque->t);
    m.tau(std::vector<double>(torque->tau, torque->tau + torque->n));
    return write(*node->torques_out, m, f, "joint_torque");
  });
}

int subtask_node_write_controller_status(subtask_node* node, long long k, double t, const char* subtask,
                                         const subtask_controller_status* status) {
  constexpr const char* f = "subtask_node_write_controller_status";
  if (const int code = require(node, &subtask_node::controller_status_out, f, "controller_status writer");
      code != SUBTASK_OK) {
    return code;
  }
  if (!subtask) return null_argument(f, "subtask");
  if (!status) return null_argument(f, "status");
  return guarded(f, [&]() -> int {
    subtask::ControllerStatus s;
    subtask::c_abi::read_status(*status, node->config.controller.params.task, node->config.model.dof, s);
    smsg::ControllerStatus m = sdds::to_msg(k, t, subtask, 0, s, false, 0.0);
    return write(*node->controller_status_out, m, f, "controller_status");
  });
}

int subtask_node_write_plant_status(subtask_node* node, long long k, double t, int clamped, int outside_limits) {
  constexpr const char* f = "subtask_node_write_plant_status";
  if (const int code = require(node, &subtask_node::plant_status_out, f, "plant_status writer"); code != SUBTASK_OK) {
    return code;
  }
  return guarded(f, [&]() -> int {
    smsg::PlantStatus m;
    m.k(k);
    m.t(t);
    m.clamped(clamped != 0);
    m.outside_limits(outside_limits != 0);
    return write(*node->plant_status_out, m, f, "plant_status");
  });
}

void subtask_node_close(subtask_node* node) {
  if (!node) return;
  guarded("subtask_node_close", [&]() -> int {
    sdds::wait_acknowledged(node->config.dds.peer_timeout, node->states_out, node->setpoints_out, node->torques_out,
                            node->controller_status_out, node->plant_status_out);
    return SUBTASK_OK;
  });
  delete node;
}

}  // extern "C"
