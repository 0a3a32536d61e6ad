// An AC3D model as the Scene tachyon-nox renders of it (docs/ac3d.md). AC3D files have no
// camera, light or background; Tachyon's reader gives every one the same: a 512 x 512 image, a
// camera at (0, 0, -5) looking along +z with y up and zoom 1, one white light of radius 1 at
// (0, 0, -100) casting hard shadows, a black background, ray depth 6 and no antialiasing.
#pragma once

#include "common/scene/ac3d/ac3d_model.h"
#include "common/scene/scene.h"

namespace fastrt::ac3d {

// Materials map as Tachyon's: the texture colour is rgb and its coefficients are the means of
// rgb (diffuse), amb (ambient) and spec (mirror reflection); opacity 1 - trans, and 0 above a
// trans of 0.99. Polygons become triangle fans (r[i-1], r[0], r[i]); a smooth surface's vertex
// normals are the normalised sum of the unit normals of the object's polygons that use the
// vertex, each polygon's normal taken from its first three refs.
Scene scene_from_model(const Model& model);

}  // namespace fastrt::ac3d
