// The archive plugin's entry point: the functions of archive.cpp and
// zip_writer.cpp, for sg_submissions to call (see submissions/archive_plugin.hpp).
#include "submissions/archive_plugin.hpp"

extern "C" __attribute__((visibility("default"))) const sg::ArchiveFunctions*
sg_archive_functions() {
  static const sg::ArchiveFunctions functions{&sg::unpack_submission, &sg::write_zip};
  return &functions;
}
