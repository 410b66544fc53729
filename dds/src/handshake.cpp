#include "subtask/dds/handshake.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "subtask/dds/node.hpp"
#include "subtask/dds/topics.hpp"

namespace subtask::dds {

const char* role_name(Role r) {
  switch (r) {
    case Role::plant: return "plant";
    case Role::controller: return "controller";
    case Role::trajectory: return "trajectory";
    case Role::recorder: return "recorder";
  }
  return "";
}

namespace {

std::string host_name() {
  char host[256] = {};
  gethostname(host, sizeof(host) - 1);
  return host;
}

}  // namespace

std::string node_name(Role role) {
  return std::string(role_name(role)) + "_node[" + std::to_string(getpid()) + "@" + host_name() + "]";
}

msg::NodeAnnounce announcement(const runtime::RunConfig& c, Role role, const std::string& name) {
  msg::NodeAnnounce a;
  a.role(role_name(role));
  a.node(name);
  a.robot_digest(c.robot_digest);
  a.plant_robot_digest(c.plant_robot_digest);
  for (int i = 0; i < c.model.dof; ++i) a.joint_names().emplace_back(c.model.joint(i).name);
  a.dt(c.plant.dt);
  a.duration(c.duration);
  a.mode(mode_name(c.mode));
  a.task(task_name(c.controller.params.task));
  a.config_digest(c.config_digest);
  a.recorders(c.dds.recorders);
  return a;
}

namespace {

std::vector<std::string> names(const msg::RunStart& start) {
  std::vector<std::string> out;
  for (const auto& n : start.accepted()) out.push_back(n.to_string());
  return out;
}

std::string text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}

// The first field in which `theirs` runs another experiment than `mine`, as
// "THEM: field value, ME: field value"; "" if they agree.
std::string difference(const msg::NodeAnnounce& mine, const msg::NodeAnnounce& theirs) {
  const auto differ = [&](const std::string& field, const std::string& a, const std::string& b) {
    return theirs.node().to_string() + ": " + field + " " + b + ", " + mine.node().to_string() + ": " + field + " " + a;
  };
  if (theirs.robot_digest() != mine.robot_digest()) {
    return differ("robot (URDF and chain, SHA-256)", mine.robot_digest().to_string().substr(0, 12),
                  theirs.robot_digest().to_string().substr(0, 12));
  }
  std::vector<std::string> a, b;
  for (const auto& n : mine.joint_names()) a.push_back(n.to_string());
  for (const auto& n : theirs.joint_names()) b.push_back(n.to_string());
  if (a != b) return differ("joints", joined(a), joined(b));
  if (theirs.dt() != mine.dt()) return differ("plant.dt", text(mine.dt()), text(theirs.dt()));
  if (theirs.duration() != mine.duration()) return differ("duration", text(mine.duration()), text(theirs.duration()));
  if (theirs.mode() != mine.mode()) return differ("mode", mine.mode().to_string(), theirs.mode().to_string());
  if (theirs.task() != mine.task()) return differ("task", mine.task().to_string(), theirs.task().to_string());
  if (theirs.recorders() != mine.recorders()) {
    return differ("dds.recorders", std::to_string(mine.recorders()), std::to_string(theirs.recorders()));
  }
  return "";
}

}  // namespace

Handshake::Handshake(Participant& participant, const runtime::RunConfig& config, Role role)
    : config_(config),
      role_(role),
      name_(dds::node_name(role)),
      announce_(participant, topic::kAnnounce, role_writer_qos(topic::kAnnounce, role_name(role), config.mode, config.dds)) {
  if (role == Role::plant) {
    announcements_.emplace(participant, topic::kAnnounce, role_reader_qos(topic::kAnnounce, "plant", config.dds));
    start_out_.emplace(participant, topic::kRunStart, role_writer_qos(topic::kRunStart, "plant", config.mode, config.dds));
  } else if (role != Role::recorder) {
    start_in_.emplace(participant, topic::kRunStart, role_reader_qos(topic::kRunStart, role_name(role), config.dds));
  }
}

bool Handshake::start(const std::function<void()>& on_accepted) {
  msg::NodeAnnounce a = announcement(config_, role_, name_);
  if (!announce_.write(a)) throw NodeError("could not publish its announcement");
  if (role_ == Role::recorder) return true;
  return role_ == Role::plant ? start_as_plant() : start_as_peer(on_accepted);
}

void Handshake::refuse_if_other_plant(const msg::NodeAnnounce& a) const {
  if (a.role() == "plant" && a.node() != name_) {
    throw NodeError("refused: another plant_node (" + a.node().to_string() + ") is in this session");
  }
  if (a.plant().size() > 0 && a.plant() != name_) {
    throw NodeError("refused: this session's run already has its plant (" + a.plant().to_string() + ", named by " +
                    a.node().to_string() + ")");
  }
}

bool Handshake::next_announcement(msg::NodeAnnounce& a, Clock::time_point deadline, const std::string& waiting_for) {
  const Wait w = announcements_->take(a, deadline);
  if (w == Wait::timeout) {
    throw PeersNotFound("timed out after " + std::to_string(config_.dds.peer_timeout) + " s waiting for " + waiting_for);
  }
  if (w == Wait::ok) refuse_if_other_plant(a);
  return w == Wait::ok;
}

bool Handshake::start_as_plant() {
  const msg::NodeAnnounce mine = announcement(config_, role_, name_);
  std::optional<msg::NodeAnnounce> controller, trajectory;
  std::size_t recorders = 0;
  const auto recorders_wanted = static_cast<std::size_t>(config_.dds.recorders);
  // Takes `a` into the run, or says why not; the plant's own announcement is passed over.
  const auto consider = [&](const msg::NodeAnnounce& a) {
    if (a.node() == name_) return;
    if (a.role() == "recorder") {
      ++recorders;
    } else if (a.role() == "controller" || a.role() == "trajectory") {
      std::optional<msg::NodeAnnounce>& slot = a.role() == "controller" ? controller : trajectory;
      if (!slot) {
        slot = a;
      } else if (slot->node() != a.node()) {
        std::fprintf(stderr, "plant_node: refused %s: %s is the run's %s\n", a.node().c_str(), slot->node().c_str(),
                     a.role().c_str());
      }
    } else {
      std::fprintf(stderr, "plant_node: ignored %s (role '%s')\n", a.node().c_str(), a.role().c_str());
    }
  };
  auto deadline = peer_deadline(config_.dds);
  msg::NodeAnnounce a;
  while (!controller || !trajectory || recorders < recorders_wanted) {
    const std::string missing = !controller ? "a controller_node"
                                : !trajectory ? "a trajectory_node"
                                              : std::to_string(recorders_wanted - recorders) + " more recorder(s)";
    if (!next_announcement(a, deadline, missing + " to announce itself in this session")) return false;
    consider(a);
  }
  // What has already arrived may show that the session's run has a plant (a late second plant
  // gets the running nodes' kept announcements at once); the confirmations below make sure.
  while (announcements_->try_take(a)) {
    refuse_if_other_plant(a);
    consider(a);
  }

  msg::RunStart start;
  // Recorders take part but run no experiment of their own: they are counted, not compared.
  const std::vector<const msg::NodeAnnounce*> peers{&*controller, &*trajectory};
  start.accepted({name_, controller->node(), trajectory->node()});
  std::string reason;
  for (const msg::NodeAnnounce* peer : peers) {
    if (reason.empty()) reason = difference(mine, *peer);
  }
  for (const msg::NodeAnnounce* peer : peers) {
    if (reason.empty() && peer->config_digest() != mine.config_digest()) {
      std::fprintf(stderr, "plant_node: note: %s was started from another config (same experiment)\n",
                   peer->node().c_str());
    }
  }
  if (reason.empty() && !config_.plant_model_differs.empty()) {
    std::fprintf(stderr, "plant_node: note: its arm differs from the controller's model: %s (plant %.12s, controller %.12s)\n",
                 config_.plant_model_differs.c_str(), mine.plant_robot_digest().c_str(), mine.robot_digest().c_str());
  }
  start.go(reason.empty());
  start.reason(reason.empty() ? "" : "refused: " + reason.substr(0, 240));
  if (!start_out_->write(start)) throw NodeError("could not publish run_start");
  if (!reason.empty()) {
    wait_acknowledged(config_.dds.peer_timeout, *start_out_);  // the peers learn why before we go
    throw NodeError("the run is refused: " + reason);
  }
  // The controller and the trajectory confirm that this plant is theirs; one that runs with
  // another plant says so instead (refuse_if_other_plant() throws).
  std::vector<std::string> unconfirmed{controller->node().to_string(), trajectory->node().to_string()};
  deadline = peer_deadline(config_.dds);
  while (!unconfirmed.empty()) {
    if (!next_announcement(a, deadline, unconfirmed.front() + " to confirm the start")) return false;
    if (a.plant() == name_) {
      unconfirmed.erase(std::remove(unconfirmed.begin(), unconfirmed.end(), a.node().to_string()), unconfirmed.end());
    } else {
      consider(a);
    }
  }
  return true;
}

bool Handshake::start_as_peer(const std::function<void()>& on_accepted) {
  msg::RunStart start;
  if (!take_next<PeersNotFound>(*start_in_, start, config_.dds, "plant_node", topic::kRunStart)) return false;
  const std::vector<std::string> accepted = names(start);
  if (std::find(accepted.begin(), accepted.end(), name_) == accepted.end()) {
    throw NodeError("refused: this session's run already has its " + std::string(role_name(role_)) +
                    " (accepted: " + joined(accepted) + ")");
  }
  if (!start.go()) throw NodeError("the plant " + start.reason().to_string());
  if (on_accepted) on_accepted();
  msg::NodeAnnounce confirmed = announcement(config_, role_, name_);
  confirmed.plant(accepted.front());
  if (!announce_.write(confirmed)) throw NodeError("could not confirm the start");
  return true;
}

}  // namespace subtask::dds
