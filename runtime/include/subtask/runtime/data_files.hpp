// The project's data files (the URDF, the configs, the DDS profiles, the plotting script), found
// relative to the program or library that asks: PREFIX/share/subtask/RELATIVE, where PREFIX is
// up to four levels above the loaded object (bin/, lib/MULTIARCH/, lib/pythonX.Y/dist-packages/
// subtask/). The build tree has build/share/subtask, so built and installed programs find
// them the same way and an installed tree refers to nothing outside its prefix.
#pragma once

#include <string>

namespace subtask::runtime {

// The path of `relative` ("robots/lwa4d.urdf"): the first existing candidate, or (so that the
// error of whoever opens it names a sensible place) the one beside the running program.
std::string data_file(const std::string& relative);

}  // namespace subtask::runtime
