// The exception family is header-only; this unit anchors it in the library.
#include <suspension/common/error.hpp>
