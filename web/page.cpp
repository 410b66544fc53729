#include "subtask/web/page.hpp"

// The files are assembled into the program as they are (.incbin): a generated C array of the
// 0.7 MB script would take the compiler seconds for nothing.
#define SUBTASK_EMBED(symbol, file)                     \
  asm(".pushsection .rodata\n"                          \
      ".global " #symbol "\n" #symbol ":\n"             \
      ".incbin \"" file "\"\n"                          \
      ".global " #symbol "_end\n" #symbol "_end:\n"     \
      ".popsection\n")

SUBTASK_EMBED(subtask_web_index_html, SUBTASK_WEB_INDEX_HTML);
SUBTASK_EMBED(subtask_web_app_js, SUBTASK_WEB_APP_JS);

extern "C" const char subtask_web_index_html[], subtask_web_index_html_end[];
extern "C" const char subtask_web_app_js[], subtask_web_app_js_end[];

namespace subtask::web {

std::vector<live::StaticFile> page_files() {
  return {
      {"/index.html", "text/html; charset=utf-8",
       {subtask_web_index_html, static_cast<std::size_t>(subtask_web_index_html_end - subtask_web_index_html)}},
      {"/app.js", "text/javascript; charset=utf-8",
       {subtask_web_app_js, static_cast<std::size_t>(subtask_web_app_js_end - subtask_web_app_js)}},
  };
}

}  // namespace subtask::web
