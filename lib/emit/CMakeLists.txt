# lib/emit: writers of tcc's outputs (resolved programs, bundles, URScript, DOT, glTF; graphs as
# JSON node-link and DOT; parameter reports; fuzzy FLL and FLD; STN solutions; anchorings).
tcc_add_library(emit
  SOURCES assembly_graphs.cpp bundle_build.cpp bundle_writer.cpp fsm_dot.cpp fuzzy_writer.cpp gantt_svg.cpp gltf_writer.cpp
          infer_writer.cpp number_text.cpp report_writer.cpp resolved_writer.cpp
          schedule_writer.cpp skill_yaml.cpp svg_graph.cpp task_geometry_writer.cpp teaching_writer.cpp
          urscript_writer.cpp values.cpp yaml_out.cpp
          anchor_writer.cpp compile_outputs.cpp formats.cpp provenance.cpp stn_writer.cpp
          summary_writer.cpp transfer_svg.cpp
  PUBLIC_DEPS tcc::model tcc::support nlohmann_json::nlohmann_json
  PRIVATE_DEPS assimp::assimp)
