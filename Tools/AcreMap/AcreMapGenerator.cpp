// acre_map_generator: writes the stand-in ACRE map into a folder (default Content/Simulation/ACRE).
#include "AcreMap.h"
#include "AcresFileIO.h"

#include <cstdio>
#include <string>

int main(int Argc, char** Argv)
{
    const std::string Dir = Argc > 1 ? Argv[1] : "Content/Simulation/ACRE";
    const Acres::AcreMap::FContent C = Acres::AcreMap::Generate();
    std::string Error;
    for (const auto& [Name, Bytes] : {std::pair{"surface_polygons.json", &C.SurfacePolygonsJson},
                                      std::pair{"surfaces.u8", &C.SurfacesU8}, std::pair{"soil_units.u8", &C.SoilUnitsU8},
                                      std::pair{"soils.json", &C.SoilsJson}})
        if (!Acres::WriteFileAtomic(Dir + "/" + Name, *Bytes, Error))
        {
            std::fprintf(stderr, "acre_map_generator: %s\n", Error.c_str());
            return 1;
        }
    std::printf("wrote %s: %zu polygons\n", Dir.c_str(), C.Polygons.size());
    return 0;
}
