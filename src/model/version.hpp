// The version of this build and the git commit it was built from (stamped at build time,
// tools/cmake/git_commit.cmake).
#pragma once

namespace shoal {

const char* shoal_version();
const char* shoal_git_commit();

}  // namespace shoal
