// The exception family is header-only; this unit anchors it in the library.
#include <suspension/core/error.hpp>
