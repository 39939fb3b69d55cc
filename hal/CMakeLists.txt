# tactus_hal: device interfaces (header-only), with their backends as separate targets.
add_library(tactus_hal INTERFACE)
target_include_directories(tactus_hal INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(tactus_hal INTERFACE tactus_common)

# Device drivers over the HAL's bus interfaces (ATI Net CAN OEM, MELFA MXT): heap-free, no OS,
# the same code in tactus-fw on Linux and on the co-processor (where the toolchain drops
# exceptions and RTTI; on the host they keep RTTI for UBSan's vptr check, like hal/sim).
add_library(tactus_drivers STATIC drivers/ati_netcan.cc drivers/mxt_packet.cc drivers/mxt_arm.cc
            drivers/omni_bridge.cc drivers/datagram_can_bus.cc)
target_link_libraries(tactus_drivers PUBLIC tactus_hal PRIVATE tactus_build_flags)

if(NOT TACTUS_TARGET_M7)
  # Linux backends.
  add_library(tactus_hal_linux STATIC linux/monotonic_clock.cc linux/udp_port.cc linux/unix_port.cc linux/socketcan_bus.cc linux/can_link.cc
              linux/rt_loop.cc linux/serial_port.cc)
  target_link_libraries(tactus_hal_linux PUBLIC tactus_hal PRIVATE tactus_build_flags)
endif()

# The simulated rig (the default backend; it also builds for the M7, where firmware-in-the-
# loop images run it).
add_library(tactus_sim STATIC sim/ft_sensor_sim.cc sim/shape.cc sim/profile_shape.cc sim/objects.cc
            sim/contact_physics.cc sim/arm_sim.cc sim/rig.cc sim/omni_sim.cc
            sim/verification_probe.cc sim/ati_netcan_sim.cc sim/ati_can_bus.cc
            sim/mxt_controller_sim.cc sim/rig_peer.cc sim/fault_injection.cc
            sim/csg.cc sim/shape_generator.cc)
target_link_libraries(tactus_sim PUBLIC tactus_hal tactus_drivers tactus_core tactus_robot PRIVATE tactus_build_flags)
if(NOT TACTUS_TARGET_M7)
  # Mesh objects allocate: host builds only.
  target_sources(tactus_sim PRIVATE sim/mesh_shape.cc sim/sdf_mesher.cc sim/generated_object.cc
                 sim/scene_check.cc)
endif()

# The harness: the controller against the simulated rig in lock-step (rig_loop), the
# firmware-in-the-loop run, the scene check for an exploration. Above both: the simulator does
# not know the controller's configuration, and tactus-fw and the processor-in-the-loop image
# link neither.
add_library(tactus_harness STATIC harness/rig_loop.cc harness/fil_run.cc)
target_link_libraries(tactus_harness PUBLIC tactus_sim tactus_core tactus_robot PRIVATE tactus_build_flags)
if(NOT TACTUS_TARGET_M7)
  target_sources(tactus_harness PRIVATE harness/exploration_scene.cc)
endif()
