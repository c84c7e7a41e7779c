// tcc schema NAME: print a JSON Schema (draft-07) from spec/schema/.
#include <iostream>
#include <memory>

#include "tcc/support/embedded_file.h"

#include "commands.h"

namespace tcc::tool {

void RegisterSchema(CLI::App& app, Commands& commands) {
  auto name = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("schema", "print the JSON Schema (draft-07) of a tcc format");
  cmd->add_option("name", *name, "workflow (the tcc YAML format) or bundle (what tcc-run executes)")
      ->required();
  cmd->callback([name, &commands] {
    const EmbeddedFile* f = FindSpecFile("schema/" + *name + ".schema.json");
    if (!f) {
      std::cerr << "tcc: error: no schema named '" << *name << "'; available:";
      for (const EmbeddedFile& e : SpecFiles()) {
        if (e.path.rfind("schema/", 0) == 0) {
          std::string_view n = e.path.substr(7);
          std::cerr << " " << n.substr(0, n.find('.'));
        }
      }
      std::cerr << "\n";
      commands.exit_code = kExitUsage;
      return;
    }
    std::cout << f->data;
    commands.exit_code = kExitOk;
  });
}

}  // namespace tcc::tool
