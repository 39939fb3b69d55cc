# tactus_robot: the robot's description and the controller's configuration from it (heap-free,
# no OS; tactus-fw, the processor-in-the-loop image and the simulated rig read it).
add_library(tactus_robot STATIC robot.cc parameters.cc)
target_link_libraries(tactus_robot PUBLIC tactus_core PRIVATE tactus_build_flags)
tactus_core_rules(tactus_robot)
