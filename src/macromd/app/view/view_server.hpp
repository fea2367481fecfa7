#pragma once
// The HTTP server of `macromd view` (docs/viewer.md): the page and its assets, and a small API
// over one run directory (RunSession) and, when a scenario was opened, its editor
// (ScenarioEditor). It reads nothing else: page assets are loaded into memory at start and looked
// up by exact name; run files go through resolve_inside. Bound to 127.0.0.1 unless told
// otherwise; then every request must carry the random token printed in the URL.
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace httplib {
class Server;
}

namespace macromd::view {

class RunSession;
class ScenarioEditor;

struct ViewOptions {
  std::string target;              // a run directory or a scenario file (empty: current dir)
  std::string host = "127.0.0.1";  // anything else needs the token
  int port = 8050;                 // 0: any free port
  std::filesystem::path assets;    // folder of the built page; empty: found beside the binary
  std::filesystem::path binary;    // the macromd executable, for "run"
  bool require_token = false;      // forced on for a non-loopback host
};

class ViewServer {
 public:
  // Opens the target (InputError if it is neither a run directory nor a scenario) and binds the
  // port (RunError if it cannot).
  explicit ViewServer(ViewOptions options);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  [[nodiscard]] int port() const noexcept { return port_; }
  [[nodiscard]] std::string url() const;
  [[nodiscard]] const std::string& token() const noexcept { return token_; }
  [[nodiscard]] bool has_assets() const;
  // Serves until stop(); blocking.
  void serve();
  // Serves on a thread of its own (tests).
  void serve_in_background();
  void stop();

 private:
  void routes();
  [[nodiscard]] std::shared_ptr<RunSession> session();

  ViewOptions options_;
  std::unique_ptr<httplib::Server> http_;
  std::mutex session_mutex_;
  std::shared_ptr<RunSession> session_;
  std::unique_ptr<ScenarioEditor> editor_;
  std::string mode_;  // "run" or "scenario"
  std::filesystem::path pending_run_;
  struct Assets;
  std::unique_ptr<Assets> assets_;
  std::string token_;
  int port_ = 0;
  std::thread thread_;
};

// True for 127.0.0.0/8, ::1 and "localhost".
[[nodiscard]] bool is_loopback_host(const std::string& host);

}  // namespace macromd::view
