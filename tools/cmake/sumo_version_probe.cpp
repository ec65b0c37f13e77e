// Prints the version libsumo reports (CMakeLists.txt runs it at configure
// time), so that the `hypark` front can name it without loading libsumo.
#include <libsumo/libsumo.h>

#include <iostream>

int main() { std::cout << libsumo::Simulation::getVersion().second; }
