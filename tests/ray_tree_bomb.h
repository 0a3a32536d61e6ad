// A scene that asks for unbounded work, shared by the ray-budget unit test and the CLI test.
#pragma once

namespace fastrt::testing {

// A 1x1 image whose one pixel looks through two nested spheres that both reflect and transmit
// fully, to max_depth 64: without a budget the ray tree grows about 1.6x per bounce.
inline const char* const kRayTreeBomb = R"({
  "image": {"width": 1, "height": 1},
  "camera": {"position": [0, 0, 0], "look_at": [0, 0, 1], "up": [0, 1, 0], "fov_deg": 40},
  "background": [0.2, 0.3, 0.4],
  "sampling": {"max_depth": 64},
  "materials": {"glass": {"diffuse": [0.1, 0.1, 0.1], "reflect": 1, "transmit": 1, "ior": 1.5}},
  "lights": [{"type": "point", "position": [0, 0.5, 0]}],
  "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass"},
              {"type": "sphere", "center": [0, 0, 0], "radius": 2, "material": "glass"}]})";

}  // namespace fastrt::testing
