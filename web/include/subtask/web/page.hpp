// The live view's built-in page (web/, docs/live.md): the arm in 3-D, its paths and plots, live
// from the server that serves it or from a recording opened for replay. Its script is bundled
// from the npm packages pinned in web/package-lock.json when the project is built.
#pragma once

#include <vector>

#include "subtask/live/websocket_server.hpp"

namespace subtask::web {

// The page's files, built into the program: /index.html and /app.js.
std::vector<live::StaticFile> page_files();

}  // namespace subtask::web
