// Wording and figures that every report (terminal, JSON, HTML) shares, so
// that they say the same thing the same way.
#pragma once

#include <cstdint>
#include <string>

#include "shadergrade/pipeline.hpp"

namespace sg::report_text {

// printf with one number.
std::string format(const char* fmt, double value);

// A share as a percentage with as many digits as it needs: "0.025%", "3.1%".
std::string percent(double share);

// Points without needless decimals: "10", "4.5".
std::string points(double p);

// 12345 as "12,345".
std::string with_thousands(std::int64_t n);

// "task/scene": the key of a scene's images in an ImageIndex.
std::string scene_key(const TaskResult& task, const SceneResult& scene);

// "mean FLIP 0.0123 (limit 0.05), differing 0.31% (limit 0.1%), ..."
std::string scene_statistics(const SceneResult& scene, const Tolerance& tolerance);

}  // namespace sg::report_text
