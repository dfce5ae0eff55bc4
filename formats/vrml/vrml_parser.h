// formats/vrml/vrml_parser.h: VRML 1.0 / VRML97 text -> a tree of generic nodes (no geometry yet).
//
// Contract
// - Recursive descent over formats/vrml/vrml_tokenizer.h, one pass, for both versions; the grammar
//   differences: VRML 1.0 node bodies mix fields and child nodes, VRML97 has PROTO /
//   EXTERNPROTO / ROUTE statements, IS, and Script interface declarations.
// - Field values are parsed by their syntax, not by a type table (so unknown nodes and fields
//   are skipped correctly): a value is a [ list ], a node (DEF/USE/NULL/Type {), IS name, a run
//   of numbers and strings, a VRML 1.0 bit mask ( A | B ), or one bare word (TRUE, enums).
//   The readers (vrml1.cpp, vrml2.cpp) interpret the values of the fields they know.
// - DEF registers the node after its body; USE returns the same NodePtr (shared instance).
//   USE of an unknown name: warning, nothing there. The tree is acyclic.
// - PROTO instances are expanded while parsing: the body is copied (sharing inside the body is
//   kept), each "IS name" replaced by the instance's value or the declared default; the
//   instance is the body's first node. EXTERNPROTO instances become empty (warning).
// - Unknown node types and unknown fields of known nodes: a warning at their place; never
//   fatal. Syntax errors throw LoadError "FILE:LINE:COL: error: expected X, got Y".
// - Limits: nesting deeper than maxDepth (nodes and lists) is a LoadError, not a stack
//   overflow; PROTO expansion is capped at maxExpandedNodes copied nodes.
// - Thread-safety: no shared state.
#pragma once

#include "formats/vrml/vrml_tokenizer.h"

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace facet::vrml {

struct Node;
using NodePtr = std::shared_ptr<Node>;

struct Value {
    std::vector<double> numbers;
    std::vector<std::string> strings; // quoted strings
    std::vector<std::string> words;   // bare identifiers (TRUE, FALSE, enum and bit mask names)
    std::vector<NodePtr> nodes;       // node values (NULL is not stored)
    std::string isRef;                // "IS name" inside a PROTO body (replaced on expansion)
    std::uint32_t line = 0, column = 0;
    // Byte offsets of the value's text in the parsed data: [begin, end), brackets included
    // (for `facet info`'s count of bytes the display does not need).
    std::size_t begin = 0, end = 0;
};

struct Field {
    std::string name;
    Value value;
};

struct Node {
    std::string type; // "Transform", "Separator", ... (a PROTO instance: the body's type)
    std::string defName;
    std::vector<Field> fields;
    std::vector<NodePtr> children; // VRML 1.0 child nodes, in order
    std::uint32_t line = 0, column = 0;

    const Value* find(std::string_view name) const {
        for (const Field& f : fields)
            if (f.name == name) return &f.value;
        return nullptr;
    }
};

struct ParseLimits {
    int maxDepth = 200;
    std::size_t maxExpandedNodes = 2'000'000;
    // Numbers past this many in one value are read and checked as always but not stored in
    // Value::numbers (a caller that needs only the values' places and first numbers, such as
    // formats/model_usage.cpp, then does not hold the file's arrays in memory).
    std::size_t maxNumbersPerValue = std::numeric_limits<std::size_t>::max();
};

struct Parsed {
    Version version = Version::V2;
    std::vector<NodePtr> roots;
};

// `name` is used in messages; warnings are appended, formatted "NAME:LINE:COL: warning: ...".
Parsed parse(std::string_view data, const std::string& name, std::vector<std::string>& warnings,
             const ParseLimits& limits = {});

// "NAME:LINE:COL: warning: MESSAGE" (same shape as LoadError).
std::string formatWarning(const std::string& name, std::uint32_t line, std::uint32_t column,
                          const std::string& message);

} // namespace facet::vrml
