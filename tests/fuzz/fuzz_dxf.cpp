// Fuzz target: DXF drawings as `contourlab-cli gcode FILE.dxf --summary` reads them:
// dxflib (which reads files, so the input goes to a private temporary file), the
// chaining of entities and the path.
#include <unistd.h>

#include <fstream>

#include "fuzz_common.h"
#include "gcode/chain.h"
#include "gcode/dxf_reader.h"
#include "gcode/path_build.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string file = "/tmp/contourlab-fuzz-" + std::to_string(::getpid()) + ".dxf";
  {
    std::ofstream f(file, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  cl::fuzz::guarded("dxf", [&] {
    cl::gcode::DxfDrawing d = cl::gcode::readDxf(file, {});
    if (d.pieces.empty()) return;
    cl::gcode::Program p = cl::gcode::chainPieces(d.program, d.pieces, 0.001);
    cl::gcode::BuildOptions bo;
    bo.programFeed = false;
    bo.gapTol = 0.001;
    bo.fileForErrors = file;
    auto path = cl::gcode::buildPath(p, bo);
    (void)path->length();
  });
  return 0;
}
