# tactus_core: the deterministic, allocation-free control core. Links nothing that
# touches an OS: only tactus_common and Eigen's fixed-size types.
add_library(tactus_core STATIC
  contact/contact_detector.cc
  contact/fusion_solver.cc
  contact/gravity_calibration.cc
  contact/paper_rule.cc
  contact/projected_fit.cc
  contact/solver_config.cc
  contact/tip_contact_model.cc
  contact/tool_geometry.cc
  contact/wrench_conditioner.cc
  contact/wrench_solver.cc
  controller.cc
  controller_motion.cc
  controller_config.cc
  explore/back_off.cc
  explore/escape.cc
  explore/recovery.cc
  explore/transit.cc
  explore/lean.cc
  explore/route.cc
  explore/explorer.cc
  explore/explorer_contact.cc
  explore/transitions.cc
  explore/sweep_mission.cc
  explore/host_mission.cc
  explore/explorer_config.cc
  explore/skill_configs.cc
  explore/contact_recorder.cc
  explore/follow.cc
  explore/press.cc
  explore/types.cc
  explore/plane_planner.cc
  explore/plane_sweep.cc
  explore/top_probe.cc
  kinematics/arm_model.cc
  kinematics/forward.cc
  kinematics/inverse.cc
  motion/jerk_profile.cc
  motion/profile_eval.cc
  motion/profile_stretch.cc
  motion/pose_generator.cc
  safety/force_guard.cc
  safety/supervisor.cc
  teleop/teleop_skill.cc)
target_link_libraries(tactus_core PUBLIC tactus_common PRIVATE tactus_build_flags)
tactus_core_rules(tactus_core)
