// `macromd view [RUN_DIR | SCENARIO]`: serves the viewer's page for a run directory or the
// editor for a scenario (docs/viewer.md), on 127.0.0.1 unless --host says otherwise.
#include "macromd/app/view/view_command.hpp"

#include <fmt/format.h>

#include <csignal>
#include <iostream>

#include "macromd/app/view/view_server.hpp"

namespace macromd {
namespace {

view::ViewServer* g_server = nullptr;

extern "C" void stop_serving(int) {
  if (g_server != nullptr) g_server->stop();
}

}  // namespace

int view_command(const ViewCommandOptions& o) {
  view::ViewOptions options;
  options.target = o.target;
  options.port = o.port;
  if (!o.host.empty()) options.host = o.host;
  view::ViewServer server(options);
  if (!view::is_loopback_host(options.host))
    std::cerr << fmt::format(
        "warning: serving on {}, reachable from other machines; anyone with the URL (it holds "
        "a random token) can read this run and start runs\n",
        options.host);
  if (!server.has_assets())
    std::cerr << "warning: the viewer's page was not built; only the API is served\n";
  fmt::print("macromd view: {}\n", server.url());
  std::fflush(stdout);
  g_server = &server;
  std::signal(SIGINT, stop_serving);
  std::signal(SIGTERM, stop_serving);
  server.serve();
  g_server = nullptr;
  return 0;
}

}  // namespace macromd
