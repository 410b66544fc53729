// udp_arm_device: an arm in a process of its own, as a drive with a servo loop presents it. It
// steps the simulated arm (the config's robot, engine and q0) on its own wall clock at 1/plant.dt,
// sends a StateDatagram each cycle and applies the newest CommandDatagram. Like a real drive
// it starts braked, holds a command for --hold-cycles cycles at most and then brakes on its own,
// and stays braked. Faults to inject: --loss (datagrams lost either way), --delay-cycles (states
// sent late) and --drift-ppm (its clock runs fast or slow). Listens on 127.0.0.1 only. Its servo
// loop takes plant.realtime_priority and plant.lock_memory as the plant's loop does: a drive's
// loop runs on hardware of its own, which a process on the driver's cores stands in for.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <random>
#include <thread>

#include "subtask/runtime/command_line.hpp"
#include "subtask/runtime/exit_codes.hpp"
#include "subtask/runtime/loop_scheduling.hpp"
#include "subtask/runtime/run_config.hpp"
#include "subtask/plant_engine.hpp"
#include "udp_arm_protocol.h"

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

using Clock = std::chrono::steady_clock;

struct Options {
  std::string config_path;
  std::vector<std::string> overrides;
  int port = 0;
  long hold_cycles = 20;
  double loss = 0.0;
  int delay_cycles = 0;
  double drift_ppm = 0.0;
  unsigned seed = 1;
  double lifetime = 3600.0;
};

int run(const Options& o) {
  using namespace subtask;
  const runtime::RunConfig c = runtime::load_run_config(o.config_path, o.overrides);
  std::unique_ptr<Plant> plant = make_plant(c.plant_model, c.plant);
  plant->reset(c.q0, VectorN::Zero(c.model.dof));

  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  sockaddr_in self{};
  self.sin_family = AF_INET;
  self.sin_port = htons(static_cast<std::uint16_t>(o.port));
  self.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&self), sizeof self) != 0) {
    std::fprintf(stderr, "udp_arm_device: cannot listen on 127.0.0.1:%d: %s\n", o.port, std::strerror(errno));
    return runtime::kExitFailure;
  }
  std::fprintf(stderr, "udp_arm_device: listening on 127.0.0.1:%d, a cycle every %.6f s\n", o.port,
               c.plant.dt * (1.0 + 1e-6 * o.drift_ppm));

  std::mt19937 rng(o.seed);
  std::bernoulli_distribution lost(o.loss);
  sockaddr_in driver{};
  bool have_driver = false;
  bool braked = true;        // a drive starts with its brakes on
  bool stopped_on_its_own = false;
  std::uint64_t newest_command = 0, seq = 0, lost_states = 0, lost_commands = 0;
  long since_command = 0;
  VectorN tau = VectorN::Zero(c.model.dof);
  std::deque<udp_arm_state> delayed;

  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(c.plant.dt * (1.0 + 1e-6 * o.drift_ppm)));
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.lifetime));
  runtime::apply_loop_scheduling(c.loop);
  Clock::time_point next = Clock::now();
  while (!g_stop && Clock::now() < end) {
    next += period;
    std::this_thread::sleep_until(next);
    if (Clock::now() - next > period) next = Clock::now();  // late: the servo clock starts again
    // The newest command of those that came this cycle.
    udp_arm_command cmd{};
    sockaddr_in from{};
    socklen_t from_len = sizeof from;
    bool fresh = false;
    while (recvfrom(fd, &cmd, sizeof cmd, 0, reinterpret_cast<sockaddr*>(&from), &from_len) == sizeof cmd) {
      // A brake needs no torques: a driver that has not heard the arm yet says hello with one.
      if (cmd.magic != UDP_ARM_COMMAND_MAGIC || (!cmd.brake && cmd.joints != static_cast<std::uint32_t>(c.model.dof))) {
        continue;
      }
      if (lost(rng)) {
        ++lost_commands;
        continue;
      }
      driver = from;
      have_driver = true;
      if (cmd.seq <= newest_command) continue;
      newest_command = cmd.seq;
      fresh = true;
      if (cmd.brake) {
        braked = true;
      } else if (!stopped_on_its_own) {
        for (int i = 0; i < c.model.dof; ++i) tau[i] = cmd.tau[i];
        braked = false;
      }
    }
    since_command = fresh ? 0 : since_command + 1;
    if (!braked && since_command > o.hold_cycles) {
      braked = stopped_on_its_own = true;
      std::fprintf(stderr, "udp_arm_device: no command for %ld cycles: braking\n", since_command);
    }
    if (braked) {
      plant->step_braked();
    } else {
      plant->step(tau);
    }
    udp_arm_state s{};
    s.magic = UDP_ARM_STATE_MAGIC;
    s.joints = static_cast<std::uint32_t>(c.model.dof);
    s.seq = ++seq;
    s.braked = braked;
    for (int i = 0; i < c.model.dof; ++i) {
      s.q[i] = plant->q()[i];
      s.qd[i] = plant->qd()[i];
    }
    delayed.push_back(s);
    while (static_cast<int>(delayed.size()) > o.delay_cycles) {
      const udp_arm_state& out = delayed.front();
      if (lost(rng)) {
        ++lost_states;
      } else if (have_driver) {
        sendto(fd, &out, sizeof out, 0, reinterpret_cast<const sockaddr*>(&driver), sizeof driver);
      }
      delayed.pop_front();
    }
  }
  close(fd);
  std::fprintf(stderr, "udp_arm_device: %llu cycles, newest command %llu, lost on purpose: %llu states, %llu commands%s\n",
               static_cast<unsigned long long>(seq), static_cast<unsigned long long>(newest_command),
               static_cast<unsigned long long>(lost_states), static_cast<unsigned long long>(lost_commands),
               stopped_on_its_own ? "; braked on its own" : "");
  return runtime::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("An example arm in a process of its own: a servo loop on its own clock, state and command datagrams on UDP.",
               "udp_arm_device");
  Options o;
  app.add_option("--config", o.config_path, "the run config (JSON): its robot, q0, plant.dt and plant.engine")->required();
  subtask::runtime::add_config_overrides(app, o.overrides);
  app.add_option("--port", o.port, "the UDP port on 127.0.0.1")->required()->check(CLI::Range(1, 65535));
  app.add_option("--hold-cycles", o.hold_cycles, "cycles a command is held before the arm brakes on its own")
      ->check(CLI::Range(1L, 1000000L));
  app.add_option("--loss", o.loss, "the probability that a datagram is lost, either way")->check(CLI::Range(0.0, 1.0));
  app.add_option("--delay-cycles", o.delay_cycles, "cycles each state is sent late")->check(CLI::Range(0, 1000));
  app.add_option("--drift-ppm", o.drift_ppm, "how much faster (> 0) or slower its clock runs [ppm]")
      ->check(CLI::Range(-1e5, 1e5));
  app.add_option("--seed", o.seed, "of the injected losses");
  app.add_option("--lifetime", o.lifetime, "ends after this long [s]")->check(CLI::Range(0.1, 1e6));
  if (const auto code = subtask::runtime::parse_command_line(app, argc, argv)) return *code;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "udp_arm_device: %s\n", e.what());
    return subtask::runtime::kExitUsage;
  }
}
