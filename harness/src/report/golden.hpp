// Golden files for the report tests: the whole text of an output, kept in
// tests/data/golden/ and compared byte for byte, so that any change of
// wording or layout shows up in review as a change of that file.
//
// With SHADERGRADE_UPDATE_GOLDEN=1 in the environment a test writes its
// output over the golden file instead (`make golden`); the change is then
// reviewed with `git diff tests/data/golden`.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace sg::golden {

// tests/data/golden in the source tree.
std::filesystem::path directory();

// Whether the environment asks for the golden files to be rewritten.
bool update_requested();

// The first region where two texts differ, as a unified-style hunk: up to
// `context` lines before and after it, the expected lines marked '-' and
// the actual ones '+', each with its line number. "" when they are equal.
std::string line_diff(std::string_view expected, std::string_view actual, std::size_t context = 3);

// Every data:image/...;base64,... payload replaced with "IMAGE": the PNG
// bytes depend on the zlib that encoded them, the page around them does not.
std::string without_image_data(std::string_view text);

// Compares `actual` with the file `name` in `dir`, or (when `update`)
// writes it there. A mismatch or a missing file fails, saying how to update.
::testing::AssertionResult check_file(const std::filesystem::path& dir, const std::string& name,
                                      const std::string& actual, bool update);

// check_file in directory(), updating when update_requested().
::testing::AssertionResult matches(const std::string& name, const std::string& actual);

}  // namespace sg::golden
