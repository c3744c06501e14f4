// `shadergrade check --serve`: the prepared process a batch worker talks to.
// It loads the sheet, the scenes and the reference images once, then forks
// a child per student: a child starts with all of that in memory (shared
// with the server until written), instead of a fresh process loading the
// libraries, the sheet and some forty reference images again. The server
// itself runs no student code: every check happens in a child, with the
// limits the request names, so one student's shader cannot touch the next
// student's grade.
//
// The protocol is one JSON object per line (see batch.hpp): the server
// first says whether it is ready, then answers each request with the
// child's outcome.
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "grading/check_command.hpp"
#include "shadergrade/batch.hpp"
#include "shadergrade/render.hpp"
#include "shadergrade/report.hpp"
#include "shadergrade/supervise.hpp"

namespace sg::cli {

namespace {

void reply(const nlohmann::json& message) {
  // Replacing invalid UTF-8: the output quotes students' files.
  std::cout << message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n'
            << std::flush;
}

// The backend's description, from a child: making a GL context here would
// start llvmpipe's threads, and a forked child would get none of them.
std::optional<BackendInfo> probe_backend(Grader& grader, double time_limit, std::string& why) {
  ChildLimits limits;
  limits.wall_seconds = time_limit + 30;
  const std::string marker = "backend: ";
  const ChildOutcome probe = run_forked(
      [&] {
        auto info = grader.backend_info();
        if (!info) {
          print_diagnostics(info.diagnostics());
          return kExitSetup;
        }
        std::cout << marker << backend_json(*info).dump() << "\n";
        return kExitPass;
      },
      limits);
  const auto at = probe.output.rfind(marker);
  if (probe.exit_code != kExitPass || at == std::string::npos) {
    why = "no renderer: " + probe.output;
    return std::nullopt;
  }
  const auto end = probe.output.find('\n', at);
  auto json = nlohmann::json::parse(
      probe.output.substr(at + marker.size(), end - at - marker.size()), nullptr, false);
  if (json.is_discarded() || !json.is_object()) {
    why = "no renderer: " + probe.output;
    return std::nullopt;
  }
  return backend_from_json(json);
}

}  // namespace

int serve_checks(Grader& grader, const CheckRun& defaults) {
  std::string why;
  const auto backend = probe_backend(grader, defaults.time_limit, why);
  if (!backend) {
    reply({{"ready", false}, {"error", why}});
    return kExitSetup;
  }
  grader.assume_backend(*backend);
  load_backend_library(backend->name);
  grader.preload_references();
  // Made once here, the children forked below find glslang's built-in
  // declarations made for the versions the sheet's shaders use.
  grader.warm_up_validation(grader.sheet().reference_dir);
  grader.warm_up_validation(grader.sheet().default_student_dir);
  reply(
      {{"ready", true}, {"renderer", backend->description()}, {"backend", backend_json(*backend)}});

  std::string line;
  while (std::getline(std::cin, line)) {
    auto message = nlohmann::json::parse(line, nullptr, false);
    if (message.is_discarded() || !message.is_object()) {
      ChildOutcome unreadable;
      unreadable.output = "the check server could not read the request: " + line.substr(0, 200);
      reply(to_json(unreadable));
      continue;
    }
    const CheckRequest request = check_request_from_json(message);
    CheckRun run = defaults;
    run.student = request.student.string();
    run.out = request.out.string();
    run.json = request.json.string();
    run.grades = request.grades.string();
    run.tasks = request.tasks;
    reply(to_json(run_forked([&] { return check_student(grader, run); }, request.limits)));
  }
  return kExitPass;
}

}  // namespace sg::cli
