#include "raster/state.h"

namespace facet {

Light defaultLight(int index) {
    Light light;
    if (index == 0) {
        // Table 2.10: only light 0 has white diffuse and specular, and it is off until enabled.
        light.diffuse = {1, 1, 1, 1};
        light.specular = {1, 1, 1, 1};
    }
    return light;
}

} // namespace facet
