// The boundary between sg_submissions and the archive plugin,
// libshadergrade_archive.so, which holds everything that reads or writes an
// archive (src/archive/) and links libarchive. Linked directly, libarchive
// and the nine libraries it brings (ICU among them) cost every process some
// 2 ms at start-up, also the many that never see an archive; now only
// `grade` (whose unpacking takes folders too) and `kit` open them.
//
// Plugin and harness are built together by one compiler, so the plugin hands
// out its C++ functions as they are; only the entry point is extern "C".
#pragma once

#include "shadergrade/submissions.hpp"

namespace sg {

struct ArchiveFunctions {
  decltype(&sg::unpack_submission) unpack = nullptr;
  decltype(&sg::write_zip) write = nullptr;
};

}  // namespace sg

// The plugin's one exported symbol.
extern "C" const sg::ArchiveFunctions* sg_archive_functions();
