#include "subtask/dds/participant.hpp"

#include "subtask/dds/topics.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <unistd.h>

#include "subtask/dds/step_filter.hpp"

namespace subtask::dds {

using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// Fast DDS writes its log to stdout, where `subtask run` and dds_bench print their JSON result:
// the middleware's errors in a secure run under load ("Cannot find remote reader ...") made a
// run's result unreadable. Once per process, before the profiles are parsed: all of it to stderr.
void log_to_stderr() {
  static const bool once = [] {
    using eprosima::fastdds::dds::Log;
    auto consumer = std::make_unique<eprosima::fastdds::dds::StdoutErrConsumer>();
    consumer->stderr_threshold(Log::Kind::Info);
    Log::ClearConsumers();
    Log::RegisterConsumer(std::move(consumer));
    return true;
  }();
  (void)once;
}

// The identity a participant of `name` takes (subtask security init makes one per role).
std::string identity_of(const std::string& name) {
  for (const char* role : {"plant", "controller", "trajectory"}) {
    if (name == std::string(role) + "_node") return role;
  }
  if (name == "subtask_run" || name == "subtask_record" || name == "subtask_view") return "recorder";
  return "operator";
}

// DDS Security's built-in plugins with `identity`'s files in `dir`: PKI-DH authentication,
// access control by the signed governance and permissions documents, AES-GCM-GMAC encryption.
void secure(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& dir, const std::string& identity) {
  const auto path_of = [&](const std::string& name) {
    const std::filesystem::path path = std::filesystem::absolute(std::filesystem::path(dir) / name);
    if (!std::filesystem::exists(path)) {
      throw DdsError(path.string() + ": missing (dds.security names a folder `subtask security init` made)");
    }
    return path.string();
  };
  const auto file = [&](const std::string& name) { return "file://" + path_of(name); };
  auto& p = qos.properties().properties();
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.", access = "dds.sec.access.builtin.Access-Permissions.";
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back(auth + "identity_ca", file("ca.pem"));
  p.emplace_back(auth + "identity_certificate", file(identity + ".cert.pem"));
  const std::string key = path_of(identity + ".key.pem");
  if (::access(key.c_str(), R_OK) != 0) {  // `security init --owner` gave the role to another user
    throw DdsError(key + ": not readable by this user, so it cannot take the role '" + identity +
                   "' (subtask security init --owner; docs/security.md)");
  }
  p.emplace_back(auth + "private_key", "file://" + key);
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back(access + "permissions_ca", file("ca.pem"));
  p.emplace_back(access + "governance", file("governance.p7s"));
  p.emplace_back(access + "permissions", file(identity + ".permissions.p7s"));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

// Says on stderr when a participant that is not authenticated tries to join a secure run (it
// gets nothing and can change nothing, but someone is trying), and passes each remote writer's
// topic on to whoever asked for them.
class Listener : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  Listener(std::string name, bool secure, Participant::WriterSeen writer_seen)
      : name_(std::move(name)), secure_(secure), writer_seen_(std::move(writer_seen)) {}
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    if (!secure_ || info.status != eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT) {
      return;
    }
    std::ostringstream guid;
    guid << info.guid.guidPrefix;
    std::fprintf(stderr, "%s: refused participant %s: not authenticated (DDS Security)\n", name_.c_str(),
                 guid.str().c_str());
  }
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    if (writer_seen_ && info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) {
      writer_seen_(info.info.topicName().to_string());
    }
  }

 private:
  std::string name_;
  bool secure_;
  Participant::WriterSeen writer_seen_;
};

}  // namespace

Participant::Participant(const DdsConfig& config, const std::string& name, WriterSeen writer_seen)
    : config_(config) {
  log_to_stderr();
  DomainParticipantFactory* factory = DomainParticipantFactory::get_instance();
  if (!std::filesystem::exists(config.profiles_file)) {
    throw DdsError(config.profiles_file + ": DDS profiles file not found");
  }
  // Loading twice in one process is harmless; the profiles must be loaded before any use.
  if (factory->load_XML_profiles_file(config.profiles_file) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(config.profiles_file + ": Fast DDS could not load this XML profiles file");
  }
  eprosima::fastdds::dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(config.profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(config.profiles_file + ": no participant profile named '" + config.profile + "'");
  }
  qos.name(name);
  if (!config.security.empty()) {
    identity_ = config.identity.empty() ? identity_of(name) : config.identity;
    secure(qos, config.security, identity_);
  }
  if (!identity_.empty() || writer_seen) listener_ = std::make_unique<Listener>(name, !identity_.empty(), std::move(writer_seen));
  participant_ = factory->create_participant(static_cast<eprosima::fastdds::dds::DomainId_t>(config.domain), qos,
                                             listener_.get(), eprosima::fastdds::dds::StatusMask::none());
  if (!participant_) throw DdsError("could not create the DDS participant '" + name + "'");
  if (participant_->register_content_filter_factory(kStepFilterClass, &StepFilterFactory::instance()) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError("could not register the step filter on the DDS participant '" + name + "'");
  }
  publisher_ = participant_->create_publisher(eprosima::fastdds::dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(eprosima::fastdds::dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw DdsError("could not create a DDS publisher or subscriber");
}

std::string Participant::refusal_hint() const {
  return identity_.empty() ? "" : " (DDS Security: not permitted to identity '" + identity_ + "')";
}

Participant::~Participant() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

eprosima::fastdds::dds::Topic* Participant::topic(const std::string& name,
                                                  eprosima::fastdds::dds::TypeSupport& type) {
  const std::string full = config_.topic_name(name);
  if (const auto it = topics_.find(full); it != topics_.end()) return it->second;
  type->setName(wire_type_name(type.get_type_name(), config_).c_str());
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("could not register the type " + type.get_type_name());
  }
  eprosima::fastdds::dds::Topic* t =
      participant_->create_topic(full, type.get_type_name(), eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
  if (!t) throw DdsError("could not create the topic '" + full + "'");
  topics_.emplace(full, t);
  return t;
}

eprosima::fastdds::dds::ContentFilteredTopic* Participant::steps_from(const std::string& name,
                                                                     eprosima::fastdds::dds::TypeSupport& type,
                                                                     std::int64_t from) {
  eprosima::fastdds::dds::Topic* related = topic(name, type);
  const std::string view = config_.topic_name(name) + "/from#" + std::to_string(++filtered_topics_);
  auto* t = participant_->create_contentfilteredtopic(view, related, kStepFilterExpression, {std::to_string(from)},
                                                      kStepFilterClass);
  if (!t) throw DdsError("could not create the filtered topic '" + view + "'");
  return t;
}

}  // namespace subtask::dds
