// The DDS loop against its parts, and recording, measured in one run:
//   - lockstep steps per second across the three node processes (default profile), without
//     and with a `subtask record` process recording every topic,
//   - the recorder's throughput: small samples per second it takes in without loss,
//   - the bare round trip between two processes (joint_state out, joint_torque back, the
//     nodes' QoS and reader/writer code),
//   - the operating system's floor for it: a blocking pipe ping-pong between two processes,
//   - one plant step and one controller update, in process.
// The loop's per-step cost should be within 1.3x of round trip + plant step + controller update.
// Prints a table and one JSON line.  usage: dds_bench [--steps N]   (internal: dds_bench pong)
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <regex>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "subtask/dds/node.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/recording/mcap_reader.hpp"
#include "subtask/runtime/components.hpp"
#include "subtask/simbody/simbody_plant.hpp"

namespace subtask::bench {
namespace {

using namespace subtask::dds;
using StateWriter = Writer<msg::JointState, msg::JointStatePubSubType>;
using StateReader = Reader<msg::JointState, msg::JointStatePubSubType>;
using TorqueWriter = Writer<msg::JointTorque, msg::JointTorquePubSubType>;
using TorqueReader = Reader<msg::JointTorque, msg::JointTorquePubSubType>;

runtime::RunConfig config(int domain) {
  return runtime::load_run_config(SUBTASK_SOURCE_DIR "/configs/paper_sim1.json",
                                  {"dds.domain=" + std::to_string(domain), "dds.prefix=bench/"});
}

// Answers every joint_state with a joint_torque of the same k, until state.last.
int pong(int domain) {
  const runtime::RunConfig c = config(domain);
  Participant p(c.dds, "pong");
  StateReader states(p, topic::kJointState, step_reader_qos(c.dds));
  TorqueWriter torques(p, topic::kJointTorque, step_writer_qos(c.dds));
  if (!wait_for_peers(torques, 1, c.dds, "ping") || !wait_for_peers(states, 1, c.dds, "ping")) return 1;
  msg::JointState s;
  msg::JointTorque t;
  t.tau(std::vector<double>(7, 0.0));
  t.k(-1);  // ready: both endpoints matched from this side (the handshake in small)
  torques.write(t);
  while (states.take(s, peer_deadline(c.dds)) == Wait::ok && !s.last()) {
    t.k(s.k());
    torques.write(t);
  }
  torques.wait_acknowledged(c.dds.peer_timeout);
  return 0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

// Round trips [us] to a pong process.
std::vector<double> round_trips(const char* self, int domain, int count) {
  const pid_t child = fork();
  if (child == 0) {
    execl(self, self, "pong", std::to_string(domain).c_str(), nullptr);
    _exit(127);
  }
  const runtime::RunConfig c = config(domain);
  std::vector<double> us;
  {
    Participant p(c.dds, "ping");
    StateWriter states(p, topic::kJointState, step_writer_qos(c.dds));
    TorqueReader torques(p, topic::kJointTorque, step_reader_qos(c.dds));
    wait_for_peers(states, 1, c.dds, "pong");
    msg::JointState s;
    s.q(std::vector<double>(7, 0.1));
    s.qd(std::vector<double>(7, 0.0));
    msg::JointTorque t;
    if (torques.take(t, peer_deadline(c.dds)) != Wait::ok || t.k() != -1) throw NodeError("pong did not get ready");
    for (int k = 0; k < count + 100; ++k) {  // the first 100 warm up
      s.k(k);
      const auto start = Clock::now();
      states.write(s);
      if (torques.take(t, peer_deadline(c.dds)) != Wait::ok) throw NodeError("pong did not answer");
      if (k >= 100) us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    }
    s.last(true);
    states.write(s);
    states.wait_acknowledged(c.dds.peer_timeout);
  }
  waitpid(child, nullptr, 0);
  return us;
}

// The operating system's floor for the same exchange: round trips [us] of one byte over two
// blocking pipes between this process and a forked child, which wakes on each byte and answers.
std::vector<double> pipe_round_trips(int count) {
  int ping[2], pong[2];
  if (pipe(ping) != 0 || pipe(pong) != 0) throw NodeError("pipe() failed");
  const pid_t child = fork();
  if (child == 0) {
    char byte;
    while (read(ping[0], &byte, 1) == 1 && byte != 'q') {
      if (write(pong[1], &byte, 1) != 1) _exit(1);
    }
    _exit(0);
  }
  std::vector<double> us;
  char byte = 'p';
  for (int i = 0; i < count + 100; ++i) {  // the first 100 warm up
    const auto start = Clock::now();
    if (write(ping[1], &byte, 1) != 1 || read(pong[0], &byte, 1) != 1) throw NodeError("the pipe child did not answer");
    if (i >= 100) us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  byte = 'q';
  if (write(ping[1], &byte, 1) != 1) throw NodeError("could not stop the pipe child");
  waitpid(child, nullptr, 0);
  for (int fd : {ping[0], ping[1], pong[0], pong[1]}) close(fd);
  return us;
}

double plant_step_us(int steps) {
  const runtime::RunConfig c = config(0);
  runtime::PlantComponent plant(c, simbody::make_plant);
  runtime::JointTorque t{0, 0.0, VectorN::Constant(7, 0.5)};
  const auto start = Clock::now();
  for (int k = 0; k < steps; ++k) plant.apply(t);
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count() / steps;
}

double controller_us(int steps) {
  const runtime::RunConfig c = config(0);
  runtime::ControllerComponent controller(c);
  const runtime::TrajectoryComponent trajectory(c);
  const runtime::JointState s{0, 0.0, c.q0, VectorN::Constant(7, 0.1)};
  runtime::JointTorque out;
  ControllerStatus status;
  const auto start = Clock::now();
  for (int k = 0; k < steps; ++k) controller.compute(s, trajectory.at(k), out, status);
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count() / steps;
}

// Lockstep steps per second of the three node processes (plant_node reports it), optionally
// with a recorder of every topic.
double lockstep_steps_per_s(long steps, int domain, bool recorded) {
  const std::string bin = SUBTASK_BIN_DIR;
  const std::string sets = " --set duration=" + std::to_string(steps / 1000.0) + " --set dds.domain=" +
                           std::to_string(domain) + (recorded ? " --set dds.recorders=1" : "");
  const std::string cfg = " --config " SUBTASK_SOURCE_DIR "/configs/paper_sim1.json";
  const std::string recorder = recorded ? bin + "/subtask record --until-end --out /tmp/dds_bench_lockstep.mcap" +
                                              cfg + sets + " 2>/dev/null & "
                                        : "";
  const std::string cmd = "(" + recorder + bin + "/plant_node" + cfg + sets + " & " + bin + "/controller_node" + cfg +
                          sets + " >/dev/null & " + bin + "/trajectory_node" + cfg + sets + " & wait) 2>&1";
  FILE* out = popen(cmd.c_str(), "r");
  std::string text;
  char buf[512];
  while (fgets(buf, sizeof buf, out)) text += buf;
  pclose(out);
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(R"(\(([0-9.]+) steps/s\))"))) {
    throw std::runtime_error("the lockstep run failed:\n" + text);
  }
  return std::stod(m[1]);
}

// Small samples per second a `subtask record` process takes in, and how many reached the file.
// The publisher's KEEP_ALL writer blocks while the recorder lags, so the rate is what the
// recorder sustains without loss.
std::pair<double, std::uint64_t> recorder_throughput(int domain, int count) {
  const runtime::RunConfig c = config(domain);
  const std::string file = "/tmp/dds_bench_throughput.mcap";
  const pid_t child = fork();
  if (child == 0) {
    const std::string d = "dds.domain=" + std::to_string(domain);
    execl(SUBTASK_BIN_DIR "/subtask", "subtask", "record", "--config", SUBTASK_SOURCE_DIR "/configs/paper_sim1.json",
          "--set", d.c_str(), "--set", "dds.prefix=bench/", "--topics", "joint_torque", "--out", file.c_str(), nullptr);
    _exit(127);
  }
  double rate = 0.0;
  {
    Participant p(c.dds, "throughput");
    auto qos = step_writer_qos(c.dds);
    qos.history().kind = eprosima::fastdds::dds::KEEP_ALL_HISTORY_QOS;
    TorqueWriter torques(p, topic::kJointTorque, qos);
    wait_for_peers(torques, 1, c.dds, "the recorder");
    msg::JointTorque t;
    t.tau(std::vector<double>(7, 0.5));
    const auto start = Clock::now();
    for (int k = 0; k < count; ++k) {
      t.k(k);
      if (!torques.write(t)) throw NodeError("the recorder stopped taking samples");
    }
    torques.wait_acknowledged(60.0);
    rate = count / std::chrono::duration<double>(Clock::now() - start).count();
  }
  kill(child, SIGINT);
  waitpid(child, nullptr, 0);
  return {rate, recording::read_mcap(file).messages.size()};
}

}  // namespace
}  // namespace subtask::bench

int main(int argc, char** argv) {
  using namespace subtask::bench;
  if (argc == 3 && std::string(argv[1]) == "pong") return pong(std::stoi(argv[2]));
  long steps = 12000;
  if (argc == 3 && std::string(argv[1]) == "--steps") steps = std::stol(argv[2]);
  try {
    const std::vector<double> rtt = round_trips(argv[0], 71, 5000);
    const std::vector<double> pipe_rtt = pipe_round_trips(20000);
    const double plant = plant_step_us(2000);
    const double ctrl = controller_us(20000);
    const double rate = lockstep_steps_per_s(steps, 72, false);
    const double recorded_rate = lockstep_steps_per_s(steps, 73, true);
    constexpr int kSamples = 100000;
    const auto [throughput, recorded] = recorder_throughput(74, kSamples);
    const double per_step = 1e6 / rate;
    const double parts = median(rtt) + plant + ctrl;
    nlohmann::json line{{"lockstep_steps_per_s", rate}, {"lockstep_step_us", per_step},
                        {"lockstep_recorded_steps_per_s", recorded_rate},
                        {"recording_slowdown", 1.0 - recorded_rate / rate},
                        {"recorder_messages_per_s", throughput}, {"recorder_lost", kSamples - static_cast<long>(recorded)},
                        {"round_trip_median_us", median(rtt)}, {"round_trip_p99_us", percentile(rtt, 0.99)},
                        {"pipe_round_trip_median_us", median(pipe_rtt)},
                        {"pipe_round_trip_p99_us", percentile(pipe_rtt, 0.99)},
                        {"round_trip_over_pipe", median(rtt) / median(pipe_rtt)},
                        {"plant_step_us", plant}, {"controller_update_us", ctrl},
                        {"parts_sum_us", parts}, {"step_over_parts", per_step / parts}};
    std::printf("lockstep: %.0f steps/s (%.1f us a step)\n", rate, per_step);
    std::printf("round trip: median %.1f us, p99 %.1f us; plant step %.1f us; controller %.2f us\n",
                median(rtt), percentile(rtt, 0.99), plant, ctrl);
    std::printf("pipe round trip (the OS floor): median %.1f us, p99 %.1f us; DDS / pipe = %.1f\n", median(pipe_rtt),
                percentile(pipe_rtt, 0.99), median(rtt) / median(pipe_rtt));
    std::printf("step / (round trip + plant + controller) = %.2f\n", per_step / parts);
    std::printf("recording every topic: %.0f steps/s (%.1f %% slower); recorder: %.0f messages/s, %ld of %d lost\n",
                recorded_rate, 100.0 * (1.0 - recorded_rate / rate), throughput, kSamples - static_cast<long>(recorded),
                kSamples);
    std::printf("%s\n", line.dump().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_bench: %s\n", e.what());
    return 1;
  }
}
