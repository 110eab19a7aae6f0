// `herdsim schema`: every scenario key with its type, unit, default and description.
#include <cstdio>
#include <string>

#include "commands.hpp"
#include "scenario/schema.hpp"

namespace herdsim::app {

void registerSchema(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("schema", "List every scenario key (type, unit, default, allowed values, doc)");
  auto markdown = std::make_shared<bool>(false);
  cmd->add_flag("--markdown", *markdown, "Print scenarios/README.md (the generated key reference)");
  cmd->callback([markdown, &exit_code] {
    if (*markdown) {
      std::fputs(sim::schemaMarkdown().c_str(), stdout);
    } else {
      std::printf("key\ttype\tunit\tdefault\tallowed\tdescription\n");
      for (const sim::SchemaEntry& e : sim::scenarioSchema()) {
        std::printf("%s\t%s\t%s\t%s\t%s\t%s\n", e.path.c_str(), e.type.c_str(), e.unit.c_str(),
                    e.default_value.c_str(), e.range.c_str(), e.doc.c_str());
      }
    }
    exit_code = 0;
  });
}

}  // namespace herdsim::app
