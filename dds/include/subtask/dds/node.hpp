// What every node executable shares: its command line (--config FILE, --set key=value, --help),
// SIGINT/SIGTERM handling, exit codes and messages, and waiting for its peers.
#pragma once

#include <algorithm>
#include <functional>
#include <optional>
#include <string>

#include "subtask/dds/endpoint.hpp"
#include "subtask/runtime/run_config.hpp"
#include "subtask/runtime/exit_codes.hpp"

namespace subtask::dds {

using runtime::NodeError;
using runtime::PeersNotFound;
using runtime::kExitFailure;
using runtime::kExitInterrupted;
using runtime::kExitNoPeers;
using runtime::kExitOk;
using runtime::kExitUnsafe;
using runtime::kExitUsage;

// Parses the node's arguments, loads the config, installs the stop handlers and runs `body`,
// turning exceptions into a message "NAME: ..." on stderr and an exit code.
int run_node(int argc, char** argv, const std::string& name, const std::string& description,
             const std::function<int(const runtime::RunConfig&)>& body);

// The deadline peer_timeout from now.
Clock::time_point peer_deadline(const DdsConfig& dds);

// Waits until `endpoint` has matched `count` peers (at start-up); throws PeersNotFound naming
// `what` on timeout. Returns false if a stop was requested.
template <typename Endpoint>
bool wait_for_peers(Endpoint& endpoint, int count, const DdsConfig& dds,
                    const std::string& what) {
  const Wait w = endpoint.wait_matched(count, peer_deadline(dds));
  if (w == Wait::timeout) {
    throw PeersNotFound("timed out after " + std::to_string(dds.peer_timeout) + " s waiting for " + what +
                    " (matched " + std::to_string(endpoint.matched()) + " of " +
                    std::to_string(count) + ")");
  }
  return w == Wait::ok;
}


// The next sample `peer` publishes on `topic` (a topic name, or one and the step awaited);
// `Error` (NodeError, or PeersNotFound before the first step) naming both after
// dds.peer_timeout of silence. False if a stop was requested.
template <typename Error = NodeError, typename Reader, typename Msg>
bool take_next(Reader& reader, Msg& out, const DdsConfig& dds, const std::string& peer,
               const std::string& topic) {
  const Wait w = reader.take(out, peer_deadline(dds));
  if (w == Wait::timeout) {
    throw Error(peer + " sent no " + topic + " within " + std::to_string(dds.peer_timeout) + " s");
  }
  return w == Wait::ok;
}

// dds.resend_period as a duration.
inline Clock::duration resend_interval(const DdsConfig& dds) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dds.resend_period));
}

// A wait for a peer in slices of dds.resend_period (between them the waiter sends again or
// checks its peers) that gives up dds.peer_timeout after it began or the peer was last heard.
class ResendSlices {
 public:
  explicit ResendSlices(const DdsConfig& dds) : dds_(dds), period_(resend_interval(dds)) { restart(); }
  // The peer was heard from: dds.peer_timeout from now.
  void restart() { give_up_ = peer_deadline(dds_); }
  // Where the next slice ends.
  Clock::time_point next() const { return std::min(give_up_, Clock::now() + period_); }
  // Whether dds.peer_timeout has passed.
  bool over() const { return Clock::now() >= give_up_; }

 private:
  const DdsConfig& dds_;  // outlives the wait (the node's config)
  Clock::duration period_;
  Clock::time_point give_up_;
};

// Whether `m` is step k's sample: an older one is passed over, a newer one means samples were
// lost (NodeError).
template <typename Msg>
bool is_step(const Msg& m, std::int64_t k, const std::string& topic) {
  if (m.k() > k) {
    throw NodeError(topic + " " + std::to_string(m.k()) + " arrived while step " + std::to_string(k) +
                    " was expected: samples were lost");
  }
  return m.k() == k;
}

// The sample of step k, as every step consumer takes it: older samples (repeats, or steps a
// realtime consumer skipped) are passed over, a newer one means samples were lost, and
// dds.peer_timeout of silence, or the peer leaving (its participant gone, or its lease over),
// is NodeError as in take_next(). `ask_again()` runs every dds.resend_period while step k is
// missing (a lockstep peer whose best-effort sample was lost answers it again). False if a
// stop was requested.
template <typename Reader, typename Msg, typename Ask = void (*)()>
bool take_step(Reader& reader, std::int64_t k, Msg& out, const DdsConfig& dds, const std::string& peer,
               const std::string& topic, Ask ask_again = [] {}) {
  const ResendSlices slices(dds);
  for (;;) {
    const Wait w = reader.take(out, slices.next());
    if (w == Wait::stopped) return false;
    if (w == Wait::ok) {
      if (is_step(out, k, topic)) return true;
    } else if (slices.over()) {
      throw NodeError(peer + " sent no " + topic + " for step " + std::to_string(k) + " within " +
                      std::to_string(dds.peer_timeout) + " s");
    } else if (reader.matched() == 0) {
      throw NodeError(peer + " left before it sent " + topic + " for step " + std::to_string(k));
    } else {
      ask_again();
    }
  }
}

// take_step() without waiting: false while step k has not come.
template <typename Reader, typename Msg>
bool try_take_step(Reader& reader, std::int64_t k, Msg& out, const std::string& topic) {
  while (reader.try_take(out)) {
    if (is_step(out, k, topic)) return true;
  }
  return false;
}

// The next joint_state for a peer whose reader is best effort (lockstep_reader_qos()): as
// take_next(), but once `has_all()` (the peer has every step it needs), a plant that has left
// counts as the final state (k = final_k, last), which may have been lost on the way; a plant
// that leaves before is NodeError at once.
template <typename Reader, typename Msg, typename HasAll>
bool take_state(Reader& reader, Msg& out, std::int64_t final_k, const DdsConfig& dds, HasAll has_all) {
  const ResendSlices slices(dds);
  for (;;) {
    const Wait w = reader.take(out, slices.next());
    if (w != Wait::timeout) return w == Wait::ok;
    if (reader.matched() == 0) {
      if (!has_all()) throw NodeError("plant_node left before the run's final state");
      out.k(final_k);
      out.last(true);
      return true;
    }
    if (slices.over()) {
      throw NodeError("plant_node sent no joint_state within " + std::to_string(dds.peer_timeout) + " s");
    }
  }
}

// One writer's wait; a writer held in an optional (a role without it) has nothing to wait for.
template <typename Writer>
bool acknowledged_within(Writer& writer, double timeout_s) {
  return writer.wait_acknowledged(timeout_s);
}
template <typename Writer>
bool acknowledged_within(std::optional<Writer>& writer, double timeout_s) {
  return !writer || writer->wait_acknowledged(timeout_s);
}

// Waits until every matched reader has acknowledged everything `writers` wrote, within
// timeout_s in all. False if some sample was still unacknowledged at the deadline. Every node
// waits dds.peer_timeout before it exits, stopped or finished: a recorder that lags on a busy
// machine still gets the run's last samples, and one that died stops counting when its lease
// ends.
template <typename... Writers>
bool wait_acknowledged(double timeout_s, Writers&... writers) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  const auto left = [&] { return std::max(0.0, std::chrono::duration<double>(deadline - Clock::now()).count()); };
  return (acknowledged_within(writers, left()) && ...);
}

}  // namespace subtask::dds
