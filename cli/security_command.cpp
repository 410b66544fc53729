// `subtask security init DIR`: the files of a secure run (dds.security = DIR), made with Debian's
// openssl: a CA, one identity per role, the governance document and one permissions document
// per role, both signed by the CA (S/MIME).
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <memory>
#include <spawn.h>
#include <stdexcept>
#include <sys/stat.h>
#include <sys/wait.h>
#include <vector>

#include "commands.hpp"
#include "subtask/runtime/exit_codes.hpp"
#include "subtask/dds/topics.hpp"

extern char** environ;

namespace subtask::cli {
namespace {

constexpr const char* kDescription =
    "Makes DIR/ca.pem (and its key), DIR/ROLE.cert.pem and DIR/ROLE.key.pem for the roles plant,\n"
    "controller, trajectory, recorder and operator, DIR/governance.p7s and DIR/ROLE.permissions.p7s,\n"
    "signed by the CA. A run with --set dds.security=DIR authenticates every participant,\n"
    "encrypts every topic and lets each role publish only its own topics (docs/safety.md).";

// Who may publish and subscribe what: the topic contract's publishers (docs/topics.md). Every
// role announces itself and reads the start (the handshake); a recorder reads everything.
struct Grant {
  const char* role;
  std::vector<std::string> publish, subscribe;
};
const std::vector<Grant>& grants() {
  using namespace dds::topic;
  static const std::vector<Grant> table{
      {"plant", {kJointState, kPlantStatus, kRunStart, kAnnounce}, {kJointTorque, kAnnounce, kRunStart}},
      {"controller",
       {kJointTorque, kControllerStatus, kAppliedCommand, kAnnounce},
       {kJointState, kTaskSetpoint, kControllerCommand, kRunStart, kAnnounce}},
      {"trajectory", {kTaskSetpoint, kAnnounce}, {kJointState, kRunStart, kAnnounce}},
      {"recorder", {kAnnounce}, {"*"}},
      {"operator", {kControllerCommand}, {kControllerStatus, kAppliedCommand}},
  };
  return table;
}

// Permission rules match topic names with fnmatch, where '*' stops at '/': a topic under a
// prefix and a session of up to three levels in all ("subtask/run-42/joint_state").
std::string topics_xml(const std::vector<std::string>& topics) {
  std::string xml = "<topics>";
  for (const std::string& t : topics) {
    for (const char* levels : {"", "*/", "*/*/", "*/*/*/"}) xml += "<topic>" + std::string(levels) + t + "</topic>";
  }
  return xml + "</topics>";
}

const char* kDomains = "<domains><id_range><min>0</min><max>232</max></id_range></domains>";

std::string governance() {
  return std::string(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"><domain_access_rules><domain_rule>)") +
         kDomains + R"(
<allow_unauthenticated_participants>false</allow_unauthenticated_participants>
<enable_join_access_control>true</enable_join_access_control>
<discovery_protection_kind>ENCRYPT</discovery_protection_kind>
<liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
<rtps_protection_kind>ENCRYPT</rtps_protection_kind>
<topic_access_rules><topic_rule>
<topic_expression>*</topic_expression>
<enable_discovery_protection>true</enable_discovery_protection>
<enable_liveliness_protection>true</enable_liveliness_protection>
<enable_read_access_control>true</enable_read_access_control>
<enable_write_access_control>true</enable_write_access_control>
<metadata_protection_kind>ENCRYPT</metadata_protection_kind>
<data_protection_kind>ENCRYPT</data_protection_kind>
</topic_rule></topic_access_rules>
</domain_rule></domain_access_rules></dds>
)";
}

std::string permissions(const Grant& g) {
  return std::string(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"><permissions><grant name=")") +
         g.role + R"("><subject_name>CN=subtask )" + g.role + R"(</subject_name>
<validity><not_before>2020-01-01T00:00:00</not_before><not_after>2100-01-01T00:00:00</not_after></validity>
<allow_rule>)" + kDomains +
         "\n<publish>" + topics_xml(g.publish) + "</publish>\n<subscribe>" + topics_xml(g.subscribe) +
         R"(</subscribe>
</allow_rule><default>DENY</default></grant></permissions></dds>
)";
}

// Runs openssl with `args`, its output into `log`; throws with the log's path if it fails.
void openssl(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv{const_cast<char*>("openssl")};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0600);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  pid_t pid = -1;
  const int err = posix_spawnp(&pid, "openssl", &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (err != 0) throw std::runtime_error("cannot start openssl (Debian's package openssl)");
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("openssl " + args.front() + " failed (see " + log + ")");
  }
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

void init(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  ::umask(077);  // the private keys are the identities: readable by this user only
  const auto at = [&](const std::string& name) { return (dir / name).string(); };
  const std::string log = at("openssl.log");
  const std::vector<std::string> ec_key{"-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes"};
  std::vector<std::string> ca{"req", "-x509", "-days", "3650", "-subj", "/CN=subtask CA", "-keyout", at("ca.key.pem"),
                              "-out", at("ca.pem")};
  ca.insert(ca.end(), ec_key.begin(), ec_key.end());
  openssl(ca, log);
  const auto sign = [&](const std::string& xml, const std::string& signed_name) {
    write_file(dir / (signed_name + ".xml"), xml);
    openssl({"smime", "-sign", "-text", "-in", at(signed_name + ".xml"), "-out", at(signed_name + ".p7s"), "-signer",
             at("ca.pem"), "-inkey", at("ca.key.pem")},
            log);
  };
  sign(governance(), "governance");
  for (const Grant& g : grants()) {
    const std::string role = g.role;
    std::vector<std::string> request{"req", "-subj", "/CN=subtask " + role, "-keyout", at(role + ".key.pem"), "-out",
                                     at(role + ".csr")};
    request.insert(request.end(), ec_key.begin(), ec_key.end());
    openssl(request, log);
    openssl({"x509", "-req", "-days", "3650", "-in", at(role + ".csr"), "-CA", at("ca.pem"), "-CAkey",
             at("ca.key.pem"), "-CAcreateserial", "-out", at(role + ".cert.pem")},
            log);
    std::filesystem::remove(at(role + ".csr"));
    sign(permissions(g), role + ".permissions");
  }
  std::filesystem::remove(log);
}

}  // namespace

Run security_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  app.require_subcommand(1);
  CLI::App* init_command = app.add_subcommand("init", "make a CA, the identities and the signed documents");
  init_command->footer(kDescription);
  init_command->add_option("DIR", *dir, "the folder to make them in")->required();
  return [dir] {
    try {
      init(*dir);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "subtask security init: %s\n", e.what());
      return runtime::kExitFailure;
    }
    std::fprintf(stderr, "subtask security init: %s: a CA, 5 identities, governance and permissions\n", dir->c_str());
    return runtime::kExitOk;
  };
}

}  // namespace subtask::cli
