// subtask.Participant: DDS from Python with the C++ nodes' transports, QoS, session and start
// handshake. Samples travel as CDR bytes (a raw type that matches the project's types by name)
// and become dicts through the IDL text, so Python needs no generated code.
#include <algorithm>
#include <memory>
#include <optional>
#include <type_traits>
#include <vector>

#include "samples.hpp"
#include "subtask/dds/handshake.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/raw_type.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/recording/cdr_encoder.hpp"

namespace subtask::python {
namespace {

using recording::IdlStruct;
using RawReader = dds::Reader<dds::RawSample, dds::RawType>;
using RawWriter = dds::Writer<dds::RawSample, dds::RawType>;

// Waits in slices with the GIL released, checking for Ctrl-C between them; true when `ready`.
template <typename Try>
bool wait_interruptibly(double timeout_s, Try attempt) {
  const auto deadline = dds::Clock::now() + std::chrono::duration_cast<dds::Clock::duration>(
                                                std::chrono::duration<double>(std::max(0.0, timeout_s)));
  for (;;) {
    const auto slice_end = std::min(deadline, dds::Clock::now() + std::chrono::milliseconds(100));
    bool done;
    {
      py::gil_scoped_release unlocked;
      done = attempt(slice_end);
    }
    if (done) return true;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (dds::Clock::now() >= deadline) return false;
  }
}

// What the participant keeps of each reader and writer it made.
class EndpointBase {
 public:
  virtual ~EndpointBase() = default;
  virtual const std::string& topic() const = 0;
  virtual bool is_writer() const = 0;
  virtual int matched() = 0;
  // Waits up to `timeout` [s] until `count` peers have matched; false at the deadline.
  virtual bool wait_for_matches(int count, double timeout) = 0;
  // Waits up to `timeout` [s] for every reader's acknowledgements (a writer), without the GIL.
  virtual bool acknowledged_within(double timeout) = 0;
  virtual void close() = 0;  // deletes the DDS entity; every call after raises
};

// A reader or writer (RawReader, RawWriter) of one topic, with the project's QoS for it in
// `mode` (dds::project_topics()): a writer's as the topic's publisher, a reader's as a
// recorder's (reliable: Python code does not repair the lockstep's lost samples).
template <typename DdsEndpoint>
class Endpoint : public EndpointBase {
 public:
  Endpoint(std::shared_ptr<dds::Participant> participant, const dds::TopicInfo& topic, dds::Mode mode)
      : participant_(std::move(participant)), topic_(topic), type_(idl_type(topic.type)) {
    eprosima::fastdds::dds::TypeSupport type(new dds::RawType(topic_.type, topic_.max_size));
    const dds::DdsConfig& dds = participant_->config();
    if constexpr (std::is_same_v<DdsEndpoint, RawWriter>) {
      endpoint_.emplace(*participant_, topic_.topic, type,
                        dds::role_writer_qos(topic_.topic, topic_.publishers.front(), mode, dds));
    } else {
      endpoint_.emplace(*participant_, topic_.topic, type, dds::role_reader_qos(topic_.topic, "recorder", dds));
    }
  }
  const std::string& topic() const override { return topic_.topic; }
  bool is_writer() const override { return std::is_same_v<DdsEndpoint, RawWriter>; }
  int matched() override { return open().matched(); }
  bool wait_for_matches(int count, double timeout) override {
    DdsEndpoint& e = open();
    return wait_interruptibly(timeout, [&](dds::Clock::time_point until) {
      return e.wait_matched(count, until) == dds::Wait::ok;
    });
  }
  bool acknowledged_within(double timeout) override {
    if constexpr (std::is_same_v<DdsEndpoint, RawWriter>) return endpoint_ && endpoint_->wait_acknowledged(timeout);
    return true;
  }
  void close() override { endpoint_.reset(); }

 protected:
  DdsEndpoint& open() {
    if (!endpoint_) throw std::runtime_error("the " + topic_.topic + " endpoint's participant is closed");
    return *endpoint_;
  }

  std::shared_ptr<dds::Participant> participant_;
  dds::TopicInfo topic_;
  const IdlStruct& type_;
  std::optional<DdsEndpoint> endpoint_;
};

class Reader : public Endpoint<RawReader> {
 public:
  using Endpoint::Endpoint;

  // The oldest sample not yet taken, as a dict; None if none arrives within `timeout` [s]
  // (None: dds.peer_timeout).
  py::object take(const std::optional<double>& timeout) {
    RawReader& reader = open();
    dds::RawSample sample;
    const bool got = wait_interruptibly(timeout.value_or(participant_->config().peer_timeout),
                                        [&](dds::Clock::time_point until) {
                                          return reader.take(sample, until) == dds::Wait::ok;
                                        });
    if (!got) return py::none();
    return to_dict(type_, recording::decode_cdr(type_, sample.bytes));
  }
};

class Writer : public Endpoint<RawWriter> {
 public:
  using Endpoint::Endpoint;

  // Publishes one sample from its fields (keyword arguments named as in the IDL).
  void write(const py::kwargs& fields) {
    RawWriter& writer = open();
    dds::RawSample sample{recording::encode_cdr(type_, from_kwargs(type_, fields, topic_.topic))};
    bool ok;
    {
      py::gil_scoped_release unlocked;
      ok = writer.write(sample);
    }
    if (!ok) {
      throw std::runtime_error("could not publish on " + topic_.topic + " within dds.peer_timeout (" +
                               std::to_string(participant_->config().peer_timeout) +
                               " s): a matched reader is not taking its samples");
    }
  }

  // Waits (up to timeout [s]) until every matched reader has acknowledged every sample.
  bool wait_acknowledged(double timeout) {
    open();
    py::gil_scoped_release unlocked;
    return acknowledged_within(timeout);
  }
};

dds::Role role_named(const std::string& role) {
  for (auto [name, r] : {std::pair<const char*, dds::Role>{"plant", dds::Role::plant}, {"controller", dds::Role::controller},
                         {"trajectory", dds::Role::trajectory}, {"recorder", dds::Role::recorder}}) {
    if (role == name || role == std::string(name) + "_node") return r;
  }
  throw py::value_error("unknown role '" + role + "' (roles: plant_node, controller_node, trajectory_node, recorder)");
}

// The project topic `topic`; UnknownTopic naming the known ones otherwise.
const dds::TopicInfo& known_topic(const std::string& topic) {
  try {
    return dds::find_topic(topic);
  } catch (const dds::DdsError& e) {
    raise_unknown_topic(e.what());
  }
}

class Participant {
 public:
  Participant(const std::string& config_path, const std::optional<std::string>& session, const py::dict& set,
              const std::string& name)
      : config_(load_config(config_path, set)) {
    if (session) {
      const std::string problem = dds::session_problem(*session, config_.dds.ros2);
      if (!problem.empty()) throw py::value_error("session " + problem);
      config_.dds.session = *session;
    }
    py::gil_scoped_release unlocked;
    participant_ = std::make_shared<dds::Participant>(config_.dds, name);
  }
  ~Participant() { close(); }

  std::shared_ptr<Reader> reader(const std::string& topic) { return add<Reader>(topic); }
  std::shared_ptr<Writer> writer(const std::string& topic) { return add<Writer>(topic); }

  // The start handshake as `role`: waits until each step endpoint made so far has matched its
  // peers (a writer: step_subscribers(), a reader: its one publisher), then announces and waits
  // for the plant's RunStart (as plant: for the other nodes). Raises PeersNotFound (a
  // RuntimeError) for a timeout, RuntimeError for a refused run or a mismatch.
  void announce(const std::string& role_name) {
    open();
    if (handshake_) throw std::runtime_error("this participant has announced already");
    const dds::Role role = role_named(role_name);
    for (const auto& e : endpoints_) {
      if (!dds::is_step_topic(e->topic())) continue;
      const int count = e->is_writer() ? dds::step_subscribers(e->topic(), config_.dds) : 1;
      if (!e->wait_for_matches(count, config_.dds.peer_timeout)) {
        throw dds::PeersNotFound("timed out after " + std::to_string(config_.dds.peer_timeout) + " s waiting for " +
                                 std::to_string(count) + " peer(s) of its " + e->topic() +
                                 (e->is_writer() ? " writer" : " reader") + " (matched " +
                                 std::to_string(e->matched()) + ")");
      }
    }
    handshake_.emplace(*participant_, config_, role);
    py::gil_scoped_release unlocked;
    handshake_->start();
  }

  // Waits for every writer's samples to be acknowledged (up to dds.peer_timeout in all), as the
  // C++ nodes do before they exit, then leaves DDS. Its readers and writers stop working.
  void close() {
    if (!participant_) return;
    {
      py::gil_scoped_release unlocked;
      const auto deadline = dds::peer_deadline(config_.dds);
      for (const auto& e : endpoints_) {
        const double left = std::chrono::duration<double>(deadline - dds::Clock::now()).count();
        if (left > 0.0) e->acknowledged_within(left);
      }
      handshake_.reset();
      for (const auto& e : endpoints_) e->close();
      endpoints_.clear();
      participant_.reset();
    }
  }

  py::dict run() const { return run_info(config_); }
  std::string topic_name(const std::string& topic) const { return config_.dds.topic_name(known_topic(topic).topic); }
  std::string repr() const {
    return "<subtask.Participant domain " + std::to_string(config_.dds.domain) + ", topics " +
           config_.dds.topic_name("...") + (participant_ ? "" : ", closed") + ">";
  }

 private:
  void open() const {
    if (!participant_) throw std::runtime_error("the participant is closed");
  }
  template <typename E>
  std::shared_ptr<E> add(const std::string& topic) {
    open();
    const dds::TopicInfo& info = known_topic(topic);
    if (topic == dds::topic::kAnnounce || topic == dds::topic::kRunStart) {
      throw py::value_error("'" + topic + "' belongs to the start handshake: use announce()");
    }
    auto e = std::make_shared<E>(participant_, info, config_.mode);
    endpoints_.push_back(e);
    return e;
  }

  runtime::RunConfig config_;
  std::shared_ptr<dds::Participant> participant_;
  std::vector<std::shared_ptr<EndpointBase>> endpoints_;
  std::optional<dds::Handshake> handshake_;
};

}  // namespace

py::dict run_info(const runtime::RunConfig& config) {
  py::dict r;
  r["config"] = config.source;
  r["dt"] = config.plant.dt;
  r["duration"] = config.duration;
  r["steps"] = config.steps();
  r["mode"] = dds::mode_name(config.mode);
  r["task"] = task_name(config.controller.params.task);
  r["subtask"] = config.controller.subtask;
  r["q0"] = to_numpy(config.q0, true);
  r["session"] = config.dds.session;
  r["peer_timeout"] = config.dds.peer_timeout;
  r["resend_period"] = config.dds.resend_period;
  r["recorders"] = config.dds.recorders;
  return r;
}

void bind_participant(py::module_& m) {
  py::register_exception<dds::DdsError>(m, "DdsError", PyExc_RuntimeError);
  py::register_exception<dds::PeersNotFound>(m, "PeersNotFound", PyExc_RuntimeError);
  py::class_<Reader, std::shared_ptr<Reader>>(m, "Reader", "A reader of one topic; made by Participant.reader().")
      .def("take", &Reader::take, py::arg("timeout") = py::none(),
           R"(The oldest sample not yet taken, as a dict (one entry per IDL field; sequences of reals as
float64 arrays), or None if none arrives within timeout [s] (default: dds.peer_timeout).)")
      .def_property_readonly("matched", &Reader::matched, "publishers matched")
      .def("wait_matched", &Reader::wait_for_matches, py::arg("count"), py::arg("timeout"),
           "wait up to timeout [s] for `count` matched publishers; False at the deadline")
      .def_property_readonly("topic", &Reader::topic);
  py::class_<Writer, std::shared_ptr<Writer>>(m, "Writer", "A writer of one topic; made by Participant.writer().")
      .def("write", &Writer::write,
           R"(Publishes one sample, its fields as keyword arguments named as in the IDL (docs/topics.md);
a field left out is 0, False or empty. Blocks while a reliable reader is 1024 samples behind,
up to dds.peer_timeout (then RuntimeError). Raises ValueError for an unknown field or a value
that does not fit it.)")
      .def("wait_acknowledged", &Writer::wait_acknowledged, py::arg("timeout"),
           "wait up to timeout [s] until every matched reader has every sample")
      .def_property_readonly("matched", &Writer::matched, "subscribers matched")
      .def("wait_matched", &Writer::wait_for_matches, py::arg("count"), py::arg("timeout"),
           "wait up to timeout [s] for `count` matched subscribers; False at the deadline")
      .def_property_readonly("topic", &Writer::topic);
  py::class_<Participant>(m, "Participant", R"(A DDS participant of a run, as the C++ nodes make it.

Participant(config, session=None, set={}, name="python")
    config: a run config (its dds section gives the profile, domain, topic prefix and
    peer_timeout); session: the run's session, as `subtask run --session` (None: the config's,
    "" unless set, which is what nodes started by hand use); set: overrides as in simulate();
    name: the DDS participant's name, which DDS tools show and which, with DDS Security, picks
    the identity as the C++ programs' names do (plant_node: plant, ...; others: operator, or
    dds.identity). The start handshake announces the role's node name, ROLE[PID@HOST].

p.reader(topic) / p.writer(topic): endpoints on a project topic (joint_state, joint_torque,
task_setpoint, controller_status, plant_status, controller_command, applied_command), with
the C++ nodes' QoS. p.announce(role): the start handshake as plant_node, controller_node,
trajectory_node or recorder, once the endpoints are made; PeersNotFound if the peers do not
show up within dds.peer_timeout (a node then exits 4: subtask.node.run). p.run: dt, steps,
q0, ... of the config. Use it as a context manager (or call close()): closing waits, as the
nodes do, until every sample written is acknowledged.)")
      .def(py::init<const std::string&, const std::optional<std::string>&, const py::dict&, const std::string&>(),
           py::arg("config"), py::arg("session") = py::none(), py::arg("set") = py::dict(),
           py::arg("name") = "python")
      .def("reader", &Participant::reader, py::arg("topic"))
      .def("writer", &Participant::writer, py::arg("topic"))
      .def("announce", &Participant::announce, py::arg("role"))
      .def("close", &Participant::close)
      .def("__repr__", &Participant::repr)
      .def_property_readonly("run", &Participant::run, "what the config runs: dt [s], steps, duration [s], mode, q0 [rad], ...")
      .def("topic_name", &Participant::topic_name, py::arg("topic"), "the DDS topic name (prefix and session)")
      .def("__enter__", [](Participant& p) -> Participant& { return p; }, py::return_value_policy::reference)
      .def("__exit__", [](Participant& p, const py::args&) { p.close(); });
}

}  // namespace subtask::python
