# The documentation site (Debian's mkdocs): `mkdocs serve`, or `mkdocs build --strict` as the
# test `docs_site` does. The nav's order is also the order in which `readme_commands` runs the
# pages' `sh` blocks (after the README's).
site_name: subtask
docs_dir: docs
theme: readthedocs
strict: true
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Guides:
      - Your own arm: your-arm.md
      - Running the DDS system: running.md
      - Replacing a node: replacing-a-node.md
      - Writing a driver: drivers.md
      - Recording and analysis: recording.md
      - Watching a run live: live.md
      - Parameter sweeps: sweeps.md
      - Running across hosts: multi-host.md
      - ROS 2 and Foxglove: ros2-foxglove.md
      - Security: security.md
  - Reference:
      - The topic contract: topics.md
      - Configuration: configuration.md
      - The command line: cli.md
      - Python: python.md
      - C and Rust: c-and-rust.md
      - Safety: safety.md
  - Results:
      - The paper's runs: results.md
      - Model error: model-error.md
  - Performance: performance.md
  - Architecture:
      - Architecture: architecture.md
      - How the controller works: controller.md
      - The exact null-space law: null_space_law.md
  - Development: development.md
