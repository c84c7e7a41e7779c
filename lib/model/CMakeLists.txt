tcc_add_library(model
  SOURCES anchor.cpp bundle.cpp expr_eval.cpp expr_parse.cpp fuzzy.cpp model.cpp node.cpp skill.cpp stn.cpp units.cpp
    value.cpp
  PUBLIC_DEPS tcc::support Eigen3::Eigen)
