# Rays, samplers, Embree acceleration, intersections, camera, lights, the integrator, the
# ScenePlan and the render context: (scene, settings, pixel) -> colour.
add_library(fastrt_render STATIC
  accel.cpp
  adaptive_sampler.cpp
  camera_model.cpp
  image_textures.cpp
  integrator.cpp
  light_sampling.cpp
  procedural_textures.cpp
  render_context.cpp
  scalar_volume.cpp
  scene_plan.cpp
  shadow_transmittance.cpp
  texture_lookup.cpp
  visible_lights.cpp)
target_link_libraries(fastrt_render PUBLIC fastrt_scene fastrt_tile fastrt_image embree
                                    PRIVATE fastrt_warnings fastrt_opt)
