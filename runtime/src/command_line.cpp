#include "subtask/runtime/command_line.hpp"

#include <cstdio>

#include "version.hpp"

namespace subtask::runtime {
namespace {

// The subcommand being parsed when an error came ("subtask sim"), for the hint.
std::string command_path(const CLI::App& app) {
  std::string path = app.get_name();
  for (const CLI::App* a = &app; !a->get_subcommands().empty();) {
    a = a->get_subcommands().front();
    path += " " + a->get_name();
  }
  return path;
}

}  // namespace

const char* version() { return kVersion; }

std::string version_text(const std::string& program) {
  std::string text = program + " " + kVersion;
  if (*kGitRevision) text += std::string(" (git ") + kGitRevision + ")";
  return text;
}

void add_set_option(CLI::App& app, std::vector<std::string>& overrides) {
  app.add_option("--set", overrides, "override a config key, e.g. --set controller.kp=200 (repeatable)")
      ->type_name("KEY=VALUE");
}

void add_config_overrides(CLI::App& app, std::vector<std::string>& overrides) {
  add_set_option(app, overrides);
  // After the --set values (options take their values in the order they were added).
  app.add_option_function<std::string>(
         "--session", [&overrides](const std::string& s) { overrides.push_back("dds.session=" + s); },
         "join the DDS session NAME (the one `subtask run` prints)")
      ->type_name("NAME");
}

std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
  } catch (const CLI::CallForAllHelp&) {
    std::fputs(app.help("", CLI::AppFormatMode::All).c_str(), stdout);
  } catch (const CLI::CallForVersion&) {
    std::printf("%s\n", app.version().c_str());  // what set_version_flag was given
  } catch (const CLI::ParseError& e) {
    const std::string path = command_path(app);
    std::fprintf(stderr, "%s: %s\nRun '%s --help' for its usage.\n", path.c_str(), e.what(), path.c_str());
    return kExitUsage;
  }
  return kExitOk;
}

}  // namespace subtask::runtime
