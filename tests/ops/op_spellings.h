#pragma once
// How a style writes each operation of the compiler's op table (compiler/src/ops/op_table.cpp),
// and where the format's docs and schema name it. The checklist test walks the table and fails
// for a row without an entry here; with one, it checks every consumer of the op through it.
#include <vector>

namespace ops_checklist {

struct OpSpelling {
  const char* op;              // the table's name (OpInfo::name)
  const char* defs;            // top-level YAML the behavior needs (lights, maps, noise); "" for none
  const char* behavior;        // one layer's behavior whose compiled module holds the op
  const char* docs_term;       // text docs/style-format.md states it with, verbatim
  const char* schema_pointer;  // a JSON pointer into docs/style-format.schema.json ...
  const char* schema_term;     // ... to a string naming it; nullptr: the pointer only must exist
  const char* fuzz_token;      // the token of tests/fuzz/style.dict that spells it
  // More keys of the behavior's layer, one "key: value" ("extend: 128": `outside` is only
  // allowed in a layer drawn beyond the silhouette); "" for none.
  const char* layer_keys = "";
};

const std::vector<OpSpelling>& op_spellings();

}  // namespace ops_checklist
