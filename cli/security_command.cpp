// `subtask security init DIR [--ca CA_DIR] [--owner ROLE=USER]...`: the files of a secure run
// (dds.security = DIR), made with Debian's openssl: one identity per role, the governance
// document and one permissions document per role, signed by a CA whose private key stays in
// CA_DIR, out of the runtime folder (docs/security.md, "Keys and roles").
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <pwd.h>
#include <unistd.h>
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
    "Makes DIR/ROLE.cert.pem and DIR/ROLE.key.pem for the roles plant, controller, trajectory,\n"
    "recorder and operator, DIR/governance.p7s and DIR/ROLE.permissions.p7s, signed by the CA of\n"
    "CA_DIR (made there if it has none; its key never enters DIR: keep CA_DIR offline), and\n"
    "DIR/ca.pem, the CA's certificate. --owner gives a role's key to the user its nodes run as\n"
    "(as root), so that no other user can take that role. A run with --set dds.security=DIR\n"
    "authenticates every participant, encrypts every topic and lets each role publish only its\n"
    "own topics (docs/security.md).";

// Who may publish and subscribe what: each role exactly its topics of the topic table
// (dds::project_topics()); a recorder reads everything.
struct Grant {
  const char* role;
  std::vector<std::string> publish, subscribe;
};
const std::vector<Grant>& grants() {
  static const std::vector<Grant> table = [] {
    const auto has = [](const std::vector<std::string>& roles, const std::string& role) {
      return std::find(roles.begin(), roles.end(), role) != roles.end();
    };
    std::vector<Grant> out;
    for (const char* role : {"plant", "controller", "trajectory", "recorder", "operator"}) {
      Grant g{role, {}, {}};
      for (const dds::TopicInfo& t : dds::project_topics()) {
        if (has(t.publishers, role)) g.publish.push_back(t.topic);
        if (has(t.subscribers, role)) g.subscribe.push_back(t.topic);
      }
      if (g.role == std::string("recorder")) g.subscribe = {"*"};
      out.push_back(g);
    }
    return out;
  }();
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

struct InitOptions {
  std::string dir, ca_dir;                   // ca_dir: DIR-ca unless given
  std::vector<std::string> owners;           // ROLE=USER
  std::string ca() const { return ca_dir.empty() ? dir + "-ca" : ca_dir; }
};

// The users given keys by --owner, by role; throws for an unknown role or user, or without root.
std::map<std::string, uid_t> key_owners(const std::vector<std::string>& owners) {
  std::map<std::string, uid_t> by_role;
  for (const std::string& o : owners) {
    const auto eq = o.find('=');
    const std::string role = o.substr(0, eq), user = eq == std::string::npos ? "" : o.substr(eq + 1);
    const bool known = std::any_of(grants().begin(), grants().end(), [&](const Grant& g) { return role == g.role; });
    if (!known || user.empty()) {
      throw std::invalid_argument("--owner " + o + ": expected ROLE=USER, ROLE one of the five roles");
    }
    const passwd* pw = ::getpwnam(user.c_str());
    if (!pw) throw std::invalid_argument("--owner " + o + ": no user '" + user + "' on this host");
    by_role[role] = pw->pw_uid;
  }
  if (!by_role.empty() && ::geteuid() != 0) {
    throw std::invalid_argument("--owner gives keys to other users: run as root");
  }
  return by_role;
}

void init(const InitOptions& o) {
  const std::map<std::string, uid_t> owners = key_owners(o.owners);
  const std::filesystem::path dir = o.dir, ca_dir = o.ca();
  ::umask(077);  // private keys: readable by their owner only
  std::filesystem::create_directories(ca_dir);
  std::filesystem::create_directories(dir);
  // Everything in DIR but the keys is public; every role's user must be able to read it.
  std::filesystem::permissions(dir, std::filesystem::perms::owner_all | std::filesystem::perms::group_read |
                                        std::filesystem::perms::group_exec | std::filesystem::perms::others_read |
                                        std::filesystem::perms::others_exec);
  const auto at = [&](const std::string& name) { return (dir / name).string(); };
  const std::string ca_key = (ca_dir / "ca.key.pem").string(), ca_cert = (ca_dir / "ca.pem").string();
  const std::string log = (ca_dir / "openssl.log").string();
  const std::vector<std::string> ec_key{"-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes"};
  if (!std::filesystem::exists(ca_key) || !std::filesystem::exists(ca_cert)) {
    std::vector<std::string> ca{"req", "-x509", "-days", "3650", "-subj", "/CN=subtask CA", "-keyout", ca_key,
                                "-out", ca_cert};
    ca.insert(ca.end(), ec_key.begin(), ec_key.end());
    openssl(ca, log);
  }
  const auto make_public = [](const std::string& path) {
    std::filesystem::permissions(path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write |
                                           std::filesystem::perms::group_read | std::filesystem::perms::others_read);
  };
  std::filesystem::copy_file(ca_cert, at("ca.pem"), std::filesystem::copy_options::overwrite_existing);
  make_public(at("ca.pem"));
  const auto sign = [&](const std::string& xml, const std::string& signed_name) {
    write_file(dir / (signed_name + ".xml"), xml);
    openssl({"smime", "-sign", "-text", "-in", at(signed_name + ".xml"), "-out", at(signed_name + ".p7s"), "-signer",
             ca_cert, "-inkey", ca_key},
            log);
    make_public(at(signed_name + ".xml"));
    make_public(at(signed_name + ".p7s"));
  };
  sign(governance(), "governance");
  for (const Grant& g : grants()) {
    const std::string role = g.role;
    std::vector<std::string> request{"req", "-subj", "/CN=subtask " + role, "-keyout", at(role + ".key.pem"), "-out",
                                     at(role + ".csr")};
    request.insert(request.end(), ec_key.begin(), ec_key.end());
    openssl(request, log);
    openssl({"x509", "-req", "-days", "3650", "-in", at(role + ".csr"), "-CA", ca_cert, "-CAkey", ca_key,
             "-CAcreateserial", "-out", at(role + ".cert.pem")},
            log);
    std::filesystem::remove(at(role + ".csr"));
    make_public(at(role + ".cert.pem"));
    sign(permissions(g), role + ".permissions");
    if (const auto owner = owners.find(role); owner != owners.end()) {
      if (::chown(at(role + ".key.pem").c_str(), owner->second, static_cast<gid_t>(-1)) != 0) {
        throw std::runtime_error(at(role + ".key.pem") + ": cannot give it to user " + std::to_string(owner->second) +
                                 " (" + std::strerror(errno) + ")");
      }
    }
  }
  std::filesystem::remove(log);
}

}  // namespace

Run security_command(CLI::App& app) {
  auto o = std::make_shared<InitOptions>();
  app.require_subcommand(1);
  CLI::App* init_command = app.add_subcommand("init", "make the identities and the signed documents, and a CA");
  init_command->footer(kDescription);
  init_command->add_option("DIR", o->dir, "the runtime folder to make them in (dds.security)")->required();
  init_command->add_option("--ca", o->ca_dir, "the CA's folder (default DIR-ca): its key signs, and stays there")
      ->type_name("CA_DIR");
  init_command->add_option("--owner", o->owners, "give ROLE's private key to USER (as root; repeatable)")
      ->type_name("ROLE=USER");
  return [o] {
    try {
      init(*o);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "subtask security init: %s\n", e.what());
      return runtime::kExitUsage;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "subtask security init: %s\n", e.what());
      return runtime::kExitFailure;
    }
    std::fprintf(stderr, "subtask security init: %s: 5 identities, governance and permissions, signed by the CA of %s\n",
                 o->dir.c_str(), o->ca().c_str());
    return runtime::kExitOk;
  };
}

}  // namespace subtask::cli
