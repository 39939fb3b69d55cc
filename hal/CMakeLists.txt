# tactus_hal: device interfaces (header-only), with their backends as separate targets.
add_library(tactus_hal INTERFACE)
target_include_directories(tactus_hal INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(tactus_hal INTERFACE tactus_common)

if(NOT TACTUS_TARGET_M7)
  # Linux backends.
  add_library(tactus_hal_linux STATIC linux/monotonic_clock.cc)
  target_link_libraries(tactus_hal_linux PUBLIC tactus_hal PRIVATE tactus_build_flags)
endif()

# The simulated rig (the default backend; it also builds for the M7, where firmware-in-the-
# loop images run it).
add_library(tactus_sim STATIC sim/ft_sensor_sim.cc sim/shape.cc sim/profile_shape.cc sim/objects.cc
            sim/contact_physics.cc sim/arm_sim.cc sim/rig.cc sim/omni_sim.cc
            sim/verification_probe.cc sim/ati_netcan_sim.cc sim/rig_loop.cc sim/fil_run.cc)
target_link_libraries(tactus_sim PUBLIC tactus_hal tactus_core PRIVATE tactus_build_flags)
if(NOT TACTUS_TARGET_M7)
  # Mesh objects allocate: host builds only.
  target_sources(tactus_sim PRIVATE sim/mesh_shape.cc)
endif()
