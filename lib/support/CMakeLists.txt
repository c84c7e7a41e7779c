tcc_add_library(support
  SOURCES
    diagnostic.cpp
    diagnostic_engine.cpp
    embedded_file.cpp
    file_system.cpp
    output_folder.cpp
    render_machine.cpp
    render_text.cpp
    sha256.cpp
    source_manager.cpp
    json_out.cpp
    number_format.cpp
    strings.cpp
    text_escape.cpp
    utf8.cpp
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# spec/ compiled into the binary: the schemas and the standard library.
file(GLOB_RECURSE TCC_SPEC_FILES RELATIVE ${PROJECT_SOURCE_DIR}/spec CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/spec/schema/*.json ${PROJECT_SOURCE_DIR}/spec/std/*)
list(SORT TCC_SPEC_FILES)
tcc_embed_files(tcc_support SpecFiles ${PROJECT_SOURCE_DIR}/spec FILES ${TCC_SPEC_FILES})
