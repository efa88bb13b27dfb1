// OctoMap's headers, in one place: they are included as SYSTEM headers (CMake)
// because they do not build cleanly under -Wpedantic.
#pragma once

#include <octomap/OcTree.h>
#include <octomap/OcTreeKey.h>
