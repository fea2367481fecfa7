#include "macromd/app/view/view_server.hpp"

#include <fmt/format.h>
#include <httplib.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "macromd/app/view/run_session.hpp"
#include "macromd/app/view/safe_path.hpp"
#include "macromd/app/view/scenario_editor.hpp"
#include "macromd/core/error.hpp"

namespace macromd::view {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t kMaxBody = 8 << 20;  // a scenario text; frames are never uploaded

std::string random_token() {
  std::ifstream urandom("/dev/urandom", std::ios::binary);
  unsigned char bytes[16] = {};
  urandom.read(reinterpret_cast<char*>(bytes), sizeof bytes);
  if (!urandom) {
    std::random_device rd;
    for (unsigned char& b : bytes) b = static_cast<unsigned char>(rd());
  }
  std::string hex;
  for (const unsigned char b : bytes) hex += fmt::format("{:02x}", b);
  return hex;
}

// cpp-httplib compresses an answer whose type is text/*, exactly "application/json" or exactly
// "application/javascript" when the browser accepts it, with brotli at its slowest quality when
// offered (browsers do): 1.5 s for the page's 600 kB script, seconds for the JSON of a long
// thermo.csv, all of it CPU time the server takes from a run it follows. On loopback that buys
// nothing, so the script and JSON go with types it leaves alone (the charset parameter).
constexpr char kJson[] = "application/json; charset=utf-8";

std::string content_type(const fs::path& file) {
  static const std::map<std::string, std::string> kTypes = {
      {".html", "text/html; charset=utf-8"},
      {".js", "application/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".png", "image/png"},
      {".json", kJson},
      {".csv", "text/csv; charset=utf-8"},
      {".toml", "text/plain; charset=utf-8"},
      {".svg", "image/svg+xml"}};
  const auto it = kTypes.find(file.extension().string());
  return it == kTypes.end() ? "application/octet-stream" : it->second;
}

void send_json(httplib::Response& res, const json& j, int status = 200) {
  res.status = status;
  res.set_content(j.dump(), kJson);
}

void send_error(httplib::Response& res, int status, const std::string& message) {
  send_json(res, {{"error", message}}, status);
}

fs::path find_assets(const fs::path& binary) {
  if (const char* env = std::getenv("MACROMD_VIEWER_ASSETS")) return env;
  const fs::path dir = binary.parent_path();
  for (const fs::path& p : {dir / "viewer", dir / ".." / "share" / "macromd" / "viewer"})
    if (fs::exists(p / "index.html")) return p;
  return {};
}

// A non-negative integer of at most 18 digits, or -1.
long long parse_index(const std::string& text) {
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::stoll(text);
}

}  // namespace

struct ViewServer::Assets {
  std::map<std::string, std::pair<std::string, std::string>> files;  // name -> content, type
};

bool is_loopback_host(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

ViewServer::ViewServer(ViewOptions options)
    : options_(std::move(options)),
      http_(std::make_unique<httplib::Server>()),
      assets_(std::make_unique<Assets>()) {
  if (options_.binary.empty()) {
    std::error_code ec;
    options_.binary = fs::read_symlink("/proc/self/exe", ec);
  }
  const fs::path target = options_.target.empty() ? fs::current_path() : fs::path(options_.target);
  std::error_code ec;
  if (fs::is_directory(target, ec)) {
    session_ = std::make_shared<RunSession>(target);
    mode_ = "run";
  } else if (fs::is_regular_file(target, ec)) {
    editor_ = std::make_unique<ScenarioEditor>(target);
    mode_ = "scenario";
  } else {
    throw InputError(fmt::format("{}: no such run directory or scenario file", target.string()), {},
                     "macromd view RUN_DIR or macromd view SCENARIO.toml");
  }
  if (!is_loopback_host(options_.host)) options_.require_token = true;
  if (options_.require_token) token_ = random_token();

  const fs::path assets = options_.assets.empty() ? find_assets(options_.binary) : options_.assets;
  if (!assets.empty() && fs::is_directory(assets, ec))
    for (const auto& e : fs::recursive_directory_iterator(assets, ec))
      if (e.is_regular_file()) {
        std::ifstream in(e.path(), std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        assets_->files[fs::relative(e.path(), assets).generic_string()] = {text.str(),
                                                                           content_type(e.path())};
      }
  routes();
  port_ = options_.port == 0
              ? http_->bind_to_any_port(options_.host)
              : (http_->bind_to_port(options_.host, options_.port) ? options_.port : -1);
  if (port_ < 0)
    throw RunError(fmt::format("cannot listen on {}:{} (in use? try --port 0 for any free port)",
                               options_.host, options_.port));
}

ViewServer::~ViewServer() { stop(); }

bool ViewServer::has_assets() const { return assets_->files.count("index.html") > 0; }

std::string ViewServer::url() const {
  const std::string host =
      options_.host.find(':') != std::string::npos ? "[" + options_.host + "]" : options_.host;
  return fmt::format("http://{}:{}/{}", host, port_, token_.empty() ? "" : "?token=" + token_);
}

void ViewServer::serve() { http_->listen_after_bind(); }

void ViewServer::serve_in_background() {
  thread_ = std::thread([this] { http_->listen_after_bind(); });
  while (!http_->is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void ViewServer::stop() {
  if (http_) http_->stop();
  if (thread_.joinable()) thread_.join();
}

std::shared_ptr<RunSession> ViewServer::session() {
  std::lock_guard lock(session_mutex_);
  // After "run", the editor's run directory becomes the session once the run has written its
  // resolved scenario.
  if (!pending_run_.empty() && fs::exists(pending_run_ / "scenario.resolved.toml")) {
    try {
      session_ = std::make_shared<RunSession>(pending_run_);
      pending_run_.clear();
    } catch (const InputError&) {
      // Not complete yet: try on the next request.
    }
  }
  return session_;
}

void ViewServer::routes() {
  httplib::Server& s = *http_;
  s.set_payload_max_length(kMaxBody);
  s.set_read_timeout(10, 0);

  // Every request: the token when one is required; a Host header naming this server (so that a
  // web page elsewhere cannot reach it through DNS rebinding); and on POST a header that a
  // cross-site form cannot send.
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (!token_.empty() && req.get_param_value("token") != token_) {
      send_error(res, 403, "this server needs the token printed with its URL");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (token_.empty()) {
      const std::string host = req.get_header_value("Host");
      const std::string name = host.substr(0, host.rfind(':'));
      if (!host.empty() && !is_loopback_host(name) && name != "[::1]") {
        send_error(res, 403, "unexpected Host header");
        return httplib::Server::HandlerResponse::Handled;
      }
    }
    if (req.method == "POST" && req.get_header_value("X-Macromd") != "1") {
      send_error(res, 403, "POST needs the X-Macromd: 1 header");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  s.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        try {
          std::rethrow_exception(ep);
        } catch (const InputError& e) {
          send_error(res, 422, e.formatted());
        } catch (const std::out_of_range& e) {
          send_error(res, 404, e.what());
        } catch (const std::exception& e) {
          send_error(res, 500, e.what());
        } catch (...) {
          send_error(res, 500, "unknown error");
        }
      });
  s.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (res.body.empty()) send_error(res, res.status, fmt::format("HTTP {}", res.status));
  });

  const auto asset = [this](const std::string& name, httplib::Response& res) {
    const auto it = assets_->files.find(name);
    if (it == assets_->files.end()) {
      if (name == "index.html") {
        res.set_content(
            "<!doctype html><title>macromd view</title><p>The viewer's page was not built "
            "(run the normal build with node and npm installed, or set MACROMD_VIEWER_ASSETS). "
            "The API is at /api/meta.",
            "text/html; charset=utf-8");
        return;
      }
      send_error(res, 404, "no such asset");
      return;
    }
    res.set_header("Cache-Control", "no-cache");
    res.set_content(it->second.first, it->second.second.c_str());
  };
  s.Get("/",
        [asset](const httplib::Request&, httplib::Response& res) { asset("index.html", res); });
  s.Get(R"(/assets/(.+))", [asset](const httplib::Request& req, httplib::Response& res) {
    asset("assets/" + req.matches[1].str(), res);
  });

  const auto need_session = [this](httplib::Response& res) {
    std::shared_ptr<RunSession> run = session();
    if (!run) send_error(res, 404, "no run opened yet: run the scenario first");
    return run;
  };

  s.Get("/api/meta", [this](const httplib::Request&, httplib::Response& res) {
    json j;
    j["mode"] = mode_;
    if (std::shared_ptr<RunSession> run = session()) j["run"] = run->metadata();
    j["editor"] = editor_ != nullptr;
    send_json(res, j);
  });
  s.Get("/api/frames", [need_session](const httplib::Request&, httplib::Response& res) {
    if (auto run = need_session(res)) send_json(res, run->frame_index());
  });
  s.Get(R"(/api/frame/([^/]+))",
        [need_session](const httplib::Request& req, httplib::Response& res) {
          const long long k = parse_index(req.matches[1].str());
          if (k < 0) return send_error(res, 400, "a frame is a number from 0");
          if (auto run = need_session(res)) {
            // Sent from the cached packet itself (set_content would copy it).
            std::shared_ptr<const std::string> packet = run->frame(static_cast<std::size_t>(k));
            res.set_content_provider(
                packet->size(), "application/octet-stream",
                [packet](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                  return sink.write(packet->data() + offset, length);
                });
          }
        });
  s.Get("/api/thermo", [need_session](const httplib::Request&, httplib::Response& res) {
    if (auto run = need_session(res)) send_json(res, run->thermo());
  });
  s.Get("/api/fields", [need_session](const httplib::Request&, httplib::Response& res) {
    if (auto run = need_session(res)) send_json(res, run->fields());
  });
  s.Get(R"(/api/field/([^/]+)/([^/]+))", [need_session](const httplib::Request& req,
                                                        httplib::Response& res) {
    const long long step = parse_index(req.matches[2].str());
    if (step < 0) return send_error(res, 400, "a window is named by its step");
    if (auto run = need_session(res))
      res.set_content(run->field_window(req.matches[1].str(), step), "application/octet-stream");
  });
  // Raw files of the run directory (thermo.csv, PNG maps, ...), and nothing outside it.
  s.Get(R"(/files/(.*))", [need_session](const httplib::Request& req, httplib::Response& res) {
    auto run = need_session(res);
    if (!run) return;
    const ResolvedPath r = resolve_inside(run->root(), req.matches[1].str());
    if (r.verdict == PathVerdict::kForbidden) return send_error(res, 403, "outside the run");
    if (r.verdict == PathVerdict::kNotFound) return send_error(res, 404, "no such file");
    std::ifstream in(r.path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    res.set_content(text.str(), content_type(r.path).c_str());
  });

  // The editor.
  const auto need_editor = [this](httplib::Response& res) {
    if (!editor_) send_error(res, 404, "no scenario opened: start macromd view SCENARIO.toml");
    return editor_.get();
  };
  s.Get("/api/scenario", [need_editor](const httplib::Request&, httplib::Response& res) {
    if (ScenarioEditor* e = need_editor(res)) send_json(res, e->opened());
  });
  s.Post("/api/validate", [need_editor](const httplib::Request& req, httplib::Response& res) {
    if (ScenarioEditor* e = need_editor(res)) send_json(res, e->validate(req.body));
  });
  s.Post("/api/preview", [need_editor](const httplib::Request& req, httplib::Response& res) {
    if (ScenarioEditor* e = need_editor(res)) {
      bool is_json = false;
      std::string out = e->preview(req.body, is_json);
      res.set_content(out, is_json ? kJson : "application/octet-stream");
    }
  });
  s.Post("/api/save", [need_editor](const httplib::Request& req, httplib::Response& res) {
    if (ScenarioEditor* e = need_editor(res)) {
      const fs::path written = e->save(req.get_param_value("name"), req.body);
      send_json(res, {{"saved", written.string()}});
    }
  });
  s.Post("/api/run", [this, need_editor](const httplib::Request&, httplib::Response& res) {
    if (ScenarioEditor* e = need_editor(res)) {
      const fs::path run = e->start_run(options_.binary);
      {
        std::lock_guard lock(session_mutex_);
        pending_run_ = run;
      }
      send_json(res, {{"run_dir", run.string()}});
    }
  });
  s.Get("/api/run", [need_editor](const httplib::Request&, httplib::Response& res) {
    if (ScenarioEditor* e = need_editor(res)) send_json(res, e->run_status());
  });
}

}  // namespace macromd::view
