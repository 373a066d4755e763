// The installed path of <suspension/core/range.hpp> before issue 13 split common/ into core/ and io/
// (libsuspension/README.md, "Folders"): kept so that code written against the package's
// component `common` compiles unchanged. New code, and all code of this project, includes
// <suspension/core/range.hpp>.
#pragma once

#include <suspension/core/range.hpp>
