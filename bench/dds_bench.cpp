// The DDS loop against its parts, and recording, measured in one run:
//   - lockstep steps per second of the three node processes alone (default profile), and of
//     `subtask run` without and with run.mcap (every topic recorded), and with DDS Security
//     (authentication, access control, encryption; not recorded), medians of three, with the
//     CPU each took a step (all its processes) and the steps/s that CPU alone would allow,
//   - the recorder's throughput: small samples per second it takes in from several writers
//     that never wait on it, as fast as they can and paced at 50,000/s, and how many were lost,
//   - the bare round trip between two processes (joint_state out, joint_torque back, the
//     nodes' reader/writer code) with the nodes' QoS and with alternatives to it,
//   - the operating system's floor for it: a blocking pipe ping-pong between two processes,
//   - one plant step and one controller update, in process.
// The loop's per-step cost should be within 1.3x of round trip + plant step + controller update.
// Prints a table and one JSON line.
//   usage: dds_bench [--steps N] [--round-trips | --recorder | --recorder-at MESSAGES_PER_S]
// (--round-trips: those alone; --recorder, --recorder-at: the recorder alone; internal: dds_bench pong
// DOMAIN VARIANT)
#include <algorithm>
#include <condition_variable>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <thread>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <regex>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "subtask/dds/node.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/recording/mcap_reader.hpp"
#include "subtask/runtime/components.hpp"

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

// The round trip's variants: "project" (the nodes' own: reliable step writers, best-effort
// lockstep readers, pong answering on the middleware's listener thread as controller_node does),
// "project_reply_from_thread" (the same QoS, pong's own thread woken for each state, as the
// nodes did before), "reliable" (step QoS on both ends, as recorders read) and alternatives to
// the QoS (answered from pong's thread).
const std::vector<std::string> kVariants{"project", "project_reply_from_thread", "project_data_sharing", "reliable",
                                         "reliable_no_piggyback", "best_effort", "best_effort_data_sharing"};

eprosima::fastdds::dds::DataWriterQos variant_writer_qos(const std::string& v, const dds::DdsConfig& dds) {
  using namespace eprosima::fastdds::dds;
  DataWriterQos qos = step_writer_qos(dds);
  if (v == "reliable_no_piggyback") qos.reliable_writer_qos().disable_heartbeat_piggyback = true;
  if (v.rfind("best_effort", 0) == 0) qos.reliability().kind = BEST_EFFORT_RELIABILITY_QOS;
  if (v.find("data_sharing") != std::string::npos) qos.data_sharing().automatic();
  return qos;
}

eprosima::fastdds::dds::DataReaderQos variant_reader_qos(const std::string& v, const dds::DdsConfig& dds) {
  using namespace eprosima::fastdds::dds;
  DataReaderQos qos = v.rfind("reliable", 0) == 0 ? step_reader_qos(dds) : lockstep_reader_qos(dds);
  if (v.find("data_sharing") != std::string::npos) qos.data_sharing().automatic();
  return qos;
}

// Answers every joint_state with a joint_torque of the same k (k = -1 is ping's hello), until
// state.last.
int pong(int domain, const std::string& variant) {
  const runtime::RunConfig c = config(domain);
  Participant p(c.dds, "pong");
  msg::JointTorque t;
  t.tau(std::vector<double>(7, 0.0));
  if (variant == "project") {  // as controller_node: on the listener's thread, with its writer QoS
    TorqueWriter torques(p, topic::kJointTorque, answer_writer_qos(step_writer_qos(c.dds), c.dds), c.dds.peer_timeout);
    std::mutex mutex;
    std::condition_variable cv;
    StateReader* states = nullptr;  // once made
    bool done = false;
    const auto answer = [&] {
      std::lock_guard<std::mutex> lock(mutex);
      msg::JointState s;
      while (states && states->try_take(s)) {
        done |= s.last();
        t.k(s.k());
        if (!s.last()) torques.try_write(t);  // its one reader is best effort: the history never fills
      }
      if (done) cv.notify_all();
    };
    StateReader reader(p, topic::kJointState, lockstep_reader_qos(c.dds), answer);
    std::unique_lock<std::mutex> lock(mutex);
    states = &reader;
    lock.unlock();
    answer();  // anything that came before
    lock.lock();
    wait_until(cv, lock, peer_deadline(c.dds), [&] { return done; });
    states = nullptr;
    lock.unlock();
    torques.wait_acknowledged(c.dds.peer_timeout);
    return 0;
  }
  TorqueWriter torques(p, topic::kJointTorque, variant_writer_qos(variant, c.dds));
  StateReader states(p, topic::kJointState, variant_reader_qos(variant, c.dds));
  msg::JointState s;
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

// Round trips [us] to a pong process, with the QoS of `variant`. A best-effort sample may be
// lost (the hello before pong's reader matched, rarely a step), so a state not answered within
// kResend is written again; pong answers each copy, and answers to older copies are passed over.
std::vector<double> round_trips(const char* self, int domain, int count, const std::string& variant) {
  constexpr auto kResend = std::chrono::milliseconds(20);
  const pid_t child = fork();
  if (child == 0) {
    execl(self, self, "pong", std::to_string(domain).c_str(), variant.c_str(), nullptr);
    _exit(127);
  }
  const runtime::RunConfig c = config(domain);
  std::vector<double> us;
  {
    Participant p(c.dds, "ping");
    StateWriter states(p, topic::kJointState, variant_writer_qos(variant, c.dds));
    TorqueReader torques(p, topic::kJointTorque, variant_reader_qos(variant, c.dds));
    wait_for_peers(states, 1, c.dds, "pong");
    msg::JointState s;
    s.q(std::vector<double>(7, 0.1));
    s.qd(std::vector<double>(7, 0.0));
    msg::JointTorque t;
    const auto give_up = peer_deadline(c.dds);
    const auto exchange = [&](long k) {
      s.k(k);
      for (;;) {
        states.write(s);
        Wait w;
        while ((w = torques.take(t, Clock::now() + kResend)) == Wait::ok && t.k() < k) {}
        if (w == Wait::ok) return;
        if (Clock::now() >= give_up) throw NodeError("pong did not answer state " + std::to_string(k));
      }
    };
    exchange(-1);
    for (int k = 0; k < count + 100; ++k) {  // the first 100 warm up
      const auto start = Clock::now();
      exchange(k);
      if (k >= 100) us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    }
    s.last(true);  // written until pong has left
    for (const auto end = peer_deadline(c.dds); torques.matched() > 0 && Clock::now() < end;) {
      states.write(s);
      torques.take(t, Clock::now() + kResend);
    }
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
  runtime::PlantComponent plant(c);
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

// A lockstep run's pace and what it cost the machine.
struct Lockstep {
  double steps_per_s = 0.0;      // the plant's "(N steps/s", from step 0 to its final state
  double cpu_us_per_step = 0.0;  // user + system CPU of every process of the run, from start to
                                 // exit (start-up included), over its steps [us]
};

// Runs `cmd` (a lockstep run of `steps` steps) and reads its plant's "(N steps/s"; throws with
// the output otherwise. The CPU is what the shell and the processes it waited for used.
Lockstep lockstep(const std::string& cmd, long steps) {
  rusage before{}, after{};
  getrusage(RUSAGE_CHILDREN, &before);
  FILE* out = popen(cmd.c_str(), "r");
  std::string text;
  char buf[512];
  while (fgets(buf, sizeof buf, out)) text += buf;
  pclose(out);
  getrusage(RUSAGE_CHILDREN, &after);
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(R"(\(([0-9.]+) steps/s)"))) {
    throw std::runtime_error("the lockstep run failed:\n" + text);
  }
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  const double cpu = seconds(after.ru_utime) - seconds(before.ru_utime) + seconds(after.ru_stime) - seconds(before.ru_stime);
  return {std::stod(m[1]), 1e6 * cpu / static_cast<double>(steps)};
}

std::string run_sets(long steps, int domain) {
  return " --set duration=" + std::to_string(steps / 1000.0) + " --set dds.domain=" + std::to_string(domain) +
         " --set dds.prefix=bench/";
}

// The three node processes alone, started by hand.
Lockstep nodes_lockstep(long steps, int domain) {
  const std::string bin = SUBTASK_BIN_DIR;
  const std::string args = " --config " SUBTASK_SOURCE_DIR "/configs/paper_sim1.json" + run_sets(steps, domain);
  return lockstep("(" + bin + "/plant_node" + args + " & " + bin + "/controller_node" + args + " >/dev/null & " +
                  bin + "/trajectory_node" + args + " & wait) 2>&1", steps);
}

// `subtask run` (the main job's path: the nodes and the launcher, which collects every step
// and, when `recorded`, writes every topic to run.mcap), with DDS Security when `security`
// names the folder of `subtask security init`.
Lockstep run_lockstep(long steps, int domain, bool recorded, const std::string& security = "") {
  const std::string out = "/tmp/dds_bench_run_" + std::to_string(getpid());
  const Lockstep run = lockstep(std::string(SUBTASK_BIN_DIR) + "/subtask run " SUBTASK_SOURCE_DIR
                                "/configs/paper_sim1.json --out " + out + (recorded ? "" : " --no-record") +
                                (security.empty() ? "" : " --set dds.security=" + security) +
                                run_sets(steps, domain) + " 2>&1 >/dev/null", steps);
  std::filesystem::remove_all(out);
  return run;
}

// Medians of each figure over `runs`.
Lockstep median(const std::vector<Lockstep>& runs) {
  std::vector<double> rates, cpu;
  for (const Lockstep& r : runs) {
    rates.push_back(r.steps_per_s);
    cpu.push_back(r.cpu_us_per_step);
  }
  return {median(rates), median(cpu)};
}

struct Intake {
  double recorder_per_s = 0.0;  // messages/s from the first write until the recorder had all
  double writers_per_s = 0.0;   // messages/s the writers wrote them at (never waiting)
  double drain_s = 0.0;         // from the last write until the recorder had all [s]
  std::uint64_t recorded = 0;   // messages in the file
};

// What a `subtask record` process takes in from kWriters writers in parallel threads, each
// writing its share into a history deep enough that it never waits on the recorder (reliable,
// so a sample lost on the way is repaired). With rate_per_s = 0 they write as fast as they can
// (a burst: the recorder, whose shared-memory port overflows, is the bottleneck); otherwise
// they write at that rate in all, in bursts of kBurst each, which the recorder sustains if it
// has everything soon after the last write (drain_s).
Intake recorder_throughput(int domain, int count, double rate_per_s = 0.0) {
  constexpr int kBurst = 16;
  constexpr int kWriters = 4;
  const runtime::RunConfig c = config(domain);
  const std::string file = "/tmp/dds_bench_throughput_" + std::to_string(getpid()) + ".mcap";
  const pid_t child = fork();
  if (child == 0) {
    const std::string d = "dds.domain=" + std::to_string(domain);
    execl(SUBTASK_BIN_DIR "/subtask", "subtask", "record", "--config", SUBTASK_SOURCE_DIR "/configs/paper_sim1.json",
          "--set", d.c_str(), "--set", "dds.prefix=bench/", "--topics", "joint_torque", "--follow", "--out", file.c_str(),
          nullptr);  // --follow: these writers are no run, and it records until told to stop
    _exit(127);
  }
  Intake intake;
  {
    Participant p(c.dds, "throughput");
    auto qos = step_writer_qos(c.dds);
    const int share = count / kWriters;
    qos.resource_limits().max_samples = qos.resource_limits().max_samples_per_instance = share;
    qos.resource_limits().allocated_samples = share;
    std::vector<std::unique_ptr<TorqueWriter>> writers;
    for (int w = 0; w < kWriters; ++w) {
      writers.push_back(std::make_unique<TorqueWriter>(p, topic::kJointTorque, qos));
      wait_for_peers(*writers.back(), 1, c.dds, "the recorder");
    }
    const auto start = Clock::now();
    std::vector<std::thread> threads;
    const auto burst_period = std::chrono::duration<double>(rate_per_s > 0 ? kBurst * kWriters / rate_per_s : 0.0);
    for (auto& writer : writers) {
      threads.emplace_back([&writer, share, start, burst_period] {
        msg::JointTorque t;
        t.tau(std::vector<double>(7, 0.5));
        for (int k = 0; k < share; ++k) {
          if (k % kBurst == 0 && burst_period.count() > 0) {
            std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(burst_period * (k / kBurst)));
          }
          t.k(k);
          if (!writer->write(t)) throw NodeError("a writer had to wait");
        }
      });
    }
    for (auto& t : threads) t.join();
    const auto written = Clock::now();
    intake.writers_per_s = share * kWriters / std::chrono::duration<double>(written - start).count();
    for (auto& writer : writers) writer->wait_acknowledged(120.0);
    intake.recorder_per_s = share * kWriters / std::chrono::duration<double>(Clock::now() - start).count();
    intake.drain_s = std::chrono::duration<double>(Clock::now() - written).count();
  }
  kill(child, SIGINT);
  waitpid(child, nullptr, 0);
  intake.recorded = recording::read_mcap(file).messages.size();
  std::filesystem::remove(file);
  return intake;
}

}  // namespace
}  // namespace subtask::bench

int main(int argc, char** argv) {
  using namespace subtask::bench;
  if (argc == 4 && std::string(argv[1]) == "pong") return pong(std::stoi(argv[2]), argv[3]);
  long steps = 12000;
  bool round_trips_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--steps" && i + 1 < argc) {
      steps = std::stol(argv[++i]);
    } else if (a == "--round-trips") {
      round_trips_only = true;
    } else if (a == "--recorder" || (a == "--recorder-at" && i + 1 < argc)) {
      const double rate = a == "--recorder" ? 0.0 : std::stod(argv[++i]);
      const Intake intake = recorder_throughput(75, 200000, rate);
      std::printf("recorder: %.0f messages/s (writers %.0f/s), drained %.3f s after the last write, %llu recorded\n",
                  intake.recorder_per_s, intake.writers_per_s, intake.drain_s,
                  static_cast<unsigned long long>(intake.recorded));
      return 0;
    } else {
      std::fprintf(stderr, "usage: dds_bench [--steps N] [--round-trips | --recorder | --recorder-at MESSAGES_PER_S]\n");
      return 2;
    }
  }
  try {
    const std::vector<double> pipe_rtt = pipe_round_trips(20000);
    std::printf("pipe round trip (the OS floor): median %.1f us, p99 %.1f us\n", median(pipe_rtt),
                percentile(pipe_rtt, 0.99));
    nlohmann::json variants;
    std::vector<double> rtt;  // the project's
    for (const std::string& v : kVariants) {
      const std::vector<double> r = round_trips(argv[0], 71, 5000, v);
      variants[v] = {{"median_us", median(r)}, {"p99_us", percentile(r, 0.99)}};
      std::printf("round trip %-26s median %6.1f us, p99 %6.1f us (%.1f x the pipe)\n", v.c_str(), median(r),
                  percentile(r, 0.99), median(r) / median(pipe_rtt));
      if (v == "project") rtt = r;
    }
    if (round_trips_only) return 0;
    const double plant = plant_step_us(2000);
    const double ctrl = controller_us(20000);
    // Medians of three, taken in turn: the machine's speed drifts within a run of the bench.
    const std::string security = "/tmp/dds_bench_security_" + std::to_string(getpid());
    if (std::system((std::string(SUBTASK_BIN_DIR) + "/subtask security init " + security + " 2>/dev/null").c_str()) != 0) {
      throw std::runtime_error("subtask security init failed");
    }
    std::vector<Lockstep> nodes_runs, plain_runs, recorded_runs, secure_runs;
    for (int i = 0; i < 3; ++i) {
      nodes_runs.push_back(nodes_lockstep(steps, 72));
      plain_runs.push_back(run_lockstep(steps, 73, false));
      recorded_runs.push_back(run_lockstep(steps, 74, true));
      secure_runs.push_back(run_lockstep(steps, 76, false, security));
    }
    std::filesystem::remove_all(security);
    const Lockstep nodes = median(nodes_runs), plain = median(plain_runs), recorded = median(recorded_runs);
    const double nodes_rate = nodes.steps_per_s, run_rate = plain.steps_per_s, recorded_rate = recorded.steps_per_s;
    const double secure_rate = median(secure_runs).steps_per_s;
    // Steps/s if the run's CPU were its only limit: every core busy with it.
    const double cores = std::thread::hardware_concurrency();
    const auto ceiling = [&](const Lockstep& l) { return cores * 1e6 / l.cpu_us_per_step; };
    constexpr int kSamples = 200000;
    constexpr double kPacedRate = 50000;  // the goal [messages/s]
    const Intake intake = recorder_throughput(75, kSamples);
    const Intake paced = recorder_throughput(77, kSamples, kPacedRate);
    const double per_step = 1e6 / nodes_rate;
    const double parts = median(rtt) + plant + ctrl;
    const long lost = kSamples - static_cast<long>(intake.recorded);
    nlohmann::json line{{"nodes_steps_per_s", nodes_rate}, {"nodes_step_us", per_step},
                        {"run_steps_per_s", run_rate}, {"run_recorded_steps_per_s", recorded_rate},
                        {"nodes_cpu_us_per_step", nodes.cpu_us_per_step}, {"run_cpu_us_per_step", plain.cpu_us_per_step},
                        {"run_recorded_cpu_us_per_step", recorded.cpu_us_per_step}, {"cores", cores},
                        {"run_cpu_ceiling_steps_per_s", ceiling(plain)},
                        {"run_recorded_cpu_ceiling_steps_per_s", ceiling(recorded)},
                        {"recording_slowdown", 1.0 - recorded_rate / run_rate},
                        {"run_secure_steps_per_s", secure_rate}, {"secure_over_plain", secure_rate / run_rate},
                        {"recorder_messages_per_s", intake.recorder_per_s},
                        {"recorder_writers_messages_per_s", intake.writers_per_s}, {"recorder_lost", lost},
                        {"recorder_paced_writers_messages_per_s", paced.writers_per_s},
                        {"recorder_paced_messages_per_s", paced.recorder_per_s},
                        {"recorder_paced_drain_s", paced.drain_s},
                        {"recorder_paced_lost", kSamples - static_cast<long>(paced.recorded)},
                        {"round_trip_median_us", median(rtt)}, {"round_trip_p99_us", percentile(rtt, 0.99)},
                        {"pipe_round_trip_median_us", median(pipe_rtt)},
                        {"pipe_round_trip_p99_us", percentile(pipe_rtt, 0.99)},
                        {"round_trip_over_pipe", median(rtt) / median(pipe_rtt)},
                        {"plant_step_us", plant}, {"controller_update_us", ctrl},
                        {"parts_sum_us", parts}, {"step_over_parts", per_step / parts},
                        {"round_trip_variants", variants}};
    std::printf("plant step %.1f us; controller update %.2f us\n", plant, ctrl);
    std::printf("lockstep, the three nodes alone: %.0f steps/s (%.1f us a step, %.2f x round trip + plant + "
                "controller)\n", nodes_rate, per_step, per_step / parts);
    std::printf("subtask run: %.0f steps/s; every topic recorded: %.0f steps/s (%.1f %% slower)\n", run_rate,
                recorded_rate, 100.0 * (1.0 - recorded_rate / run_rate));
    std::printf("CPU a step, every process: nodes alone %.0f us, subtask run %.0f us, recorded %.0f us (on %.0f "
                "cores at most %.0f and %.0f steps/s)\n", nodes.cpu_us_per_step, plain.cpu_us_per_step,
                recorded.cpu_us_per_step, cores, ceiling(plain), ceiling(recorded));
    std::printf("subtask run with DDS Security (authenticated, access-controlled, encrypted): %.0f steps/s "
                "(%.2f x plain)\n", secure_rate, secure_rate / run_rate);
    std::printf("recorder: %.0f messages/s from 4 writers (which wrote %.0f/s), %ld of %d lost\n",
                intake.recorder_per_s, intake.writers_per_s, lost, kSamples);
    std::printf("recorder, writers paced at %.0f messages/s: %.0f messages/s, all in %.3f s after the last write, "
                "%ld of %d lost\n", paced.writers_per_s, paced.recorder_per_s, paced.drain_s,
                kSamples - static_cast<long>(paced.recorded), kSamples);
    std::printf("%s\n", line.dump().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_bench: %s\n", e.what());
    return 1;
  }
}
