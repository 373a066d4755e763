// The installed path of <suspension/io/yaml_reader.hpp> before issue 13 split common/ into core/ and io/
// (libsuspension/README.md, "Folders"): kept so that code written against the package's
// component `common` compiles unchanged. New code, and all code of this project, includes
// <suspension/io/yaml_reader.hpp>.
#pragma once

#include <suspension/io/yaml_reader.hpp>
