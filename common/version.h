// What build of romie this is, for run records: `git describe` of the checkout it was built from
// (the project version when built outside git), and the CMake build type.
#pragma once

namespace romie {

const char* version();
const char* build_type();

}  // namespace romie
