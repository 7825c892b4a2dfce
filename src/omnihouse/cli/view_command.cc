// SPDX-License-Identifier: MIT
#include "omnihouse/cli/view_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <httplib.h>
#include <spdlog/fmt/fmt.h>

#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/io/json_fields.h"
#include "omnihouse/report/served_files.h"

namespace omnihouse::cli {
namespace {

namespace fs = std::filesystem;

struct ViewArgs {
  std::string out;
  int port = 8765;
};

int Run(const ViewArgs& args) {
  std::error_code ec;
  if (!fs::is_directory(args.out, ec)) {
    std::cerr << "omnihouse view: " << args.out << ": not a folder (expected a survey's output folder, e.g. out)\n";
    return kExitBadInput;
  }
  if (!fs::exists(fs::path(args.out) / "report.html", ec))
    std::cerr << "omnihouse view: note: " << args.out << " has no report.html yet (run omnihouse survey or rebuild first)\n";
  const fs::path root = fs::absolute(args.out);
  httplib::Server server;
  server.Get(".*", [root](const httplib::Request& request, httplib::Response& response) {
    const report::ServedFile file = report::ResolveServedFile(root, request.path);
    if (file.status != report::ServedFile::Status::kOk) {
      response.status = file.status == report::ServedFile::Status::kForbidden ? 403 : 404;
      response.set_content(response.status == 403 ? "403 forbidden: outside the served folder\n" : "404 not found\n", "text/plain");
      return;
    }
    const Result<std::string> bytes = io::ReadTextFile(file.path.string());
    if (!bytes) {
      response.status = 404;
      response.set_content("404 not found\n", "text/plain");
      return;
    }
    response.set_content(*bytes, report::ContentTypeOf(file.path));
  });
  if (!server.bind_to_port("127.0.0.1", args.port)) {
    std::cerr << "omnihouse view: cannot listen on 127.0.0.1:" << args.port << " (in use? choose another with --port)\n";
    return kExitJobFailed;
  }
  std::cout << fmt::format("Serving {} at http://127.0.0.1:{}/ (the report is at /report.html). Ctrl-C stops.\n",
                           root.lexically_normal().string(), args.port)
            << std::flush;
  return server.listen_after_bind() ? kExitOk : kExitJobFailed;
}

}  // namespace

void AddViewCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand("view", "Serve a survey's output folder (report.html, the 3-D model) on 127.0.0.1");
  cmd->add_option("out", args->out, "The output folder of a survey or rebuild")->required();
  cmd->add_option("--port", args->port, "Port on 127.0.0.1")->capture_default_str()->check(CLI::Range(1, 65535));
  cmd->footer(
      "Only files inside the folder are served: '..', absolute paths and symlinks that lead out are refused.\n"
      "report.html also opens directly from the folder (file://), with no server.\n"
      "Example:\n"
      "  omnihouse view out --port 8765");
  cmd->callback([args, &exit_code] { exit_code = Run(*args); });
}

}  // namespace omnihouse::cli
