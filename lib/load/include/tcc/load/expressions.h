// Parsing every expression of a project once, at the end of loading.
#pragma once

#include "tcc/model/project.h"

namespace tcc::load {

/// Parses each expression text of \p project into its `parsed` (model::ExprText): the tree,
/// or the parser's diagnostics, which the stage that uses the expression reports (whether a
/// text is an expression at all depends on the parameter it is given to).
void ParseExpressions(model::Project& project);
/// The same for a skill and a model master read on their own (a teachingPlugin import).
void ParseExpressions(model::Skill& skill);
void ParseExpressions(model::ModelMaster& master);

}  // namespace tcc::load
