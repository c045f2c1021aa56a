# The glskin command: thin subcommands over the libraries.
add_executable(glskin
  main.cpp
  common.cpp
  cli.cpp
  model_options.cpp
  output_pattern.cpp
  camera_option.cpp
  pose_source.cpp
  crowd.cpp
  headless.cpp
  json_writer.cpp
  cmd_info.cpp
  cmd_render.cpp
  render_job.cpp
  render_plan.cpp
  render_frames.cpp
  frame_sinks.cpp
  mask_sink.cpp
  encode_worker.cpp
  shard.cpp
  orbit.cpp
  clip_overview.cpp
  annotations.cpp
  frame_annotation.cpp
  interrupt.cpp
  batch_jobs.cpp
  batch_runner.cpp
  cmd_batch.cpp
  shading_cli.cpp
  environment_option.cpp
  cmd_pose.cpp
  cmd_compare.cpp
  cmd_demo.cpp
  cmd_view.cpp
  cmd_report.cpp
)
target_compile_definitions(glskin PRIVATE GLSKIN_VERSION="${PROJECT_VERSION}")
target_link_libraries(glskin PRIVATE glskin_gltf glskin_anim glskin_anim_blend glskin_anim_ik glskin_skin glskin_gpu glskin_context glskin_image glskin_video glskin_viewer glskin_demo glskin_report
                      nlohmann_json::nlohmann_json)
install(TARGETS glskin RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
