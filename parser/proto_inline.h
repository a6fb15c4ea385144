// Inlining PROTO instances: each instance of a PROTO (or of an EXTERNPROTO that readScene
// resolved to a local file) is replaced by a copy of the PROTO body, so that viewers without
// PROTO support (X3DOM) show and play it. It is what `hanim upgrade --inline-protos` does after
// the H-Anim PROTOs became native nodes; nothing here knows about H-Anim.
//
// The copy is made the way a browser instantiates a PROTO (19775-1 §4.4.4):
// - DEF names of the body get the instance's DEF (else the PROTO name and a counter) as a
//   prefix, `ANIMATOR_TIMER`, and are made unique in the scene;
// - `field IS protoField` with an initializeOnly / inputOutput interface field takes the value
//   the instance gives, else the interface default;
// - ROUTEs of the body are copied with the new DEF names, and every scene ROUTE from or to an
//   interface field of the instance is redirected to the body nodes IS-connected to that field
//   (one ROUTE per connection; a ROUTE to a field nothing is connected to is dropped with a
//   warning);
// - the first body node takes the instance's place (and its DEF, when it has none), wherever
//   the instance is used; the other body nodes, which a browser runs but does not render, go
//   into a `Switch` (whichChoice -1) at the end of the scene.
// Instances inside the copied bodies are inlined in turn (at most ReadLimits::maxProtoDepth
// levels). PROTO declarations with no instance left are removed from the scene body.
//
// Diagnostics (warnings, at the instance): "proto-not-inlined" (an EXTERNPROTO whose file was
// not read; it stays an instance and keeps its declaration), "proto-route-unconnected",
// "proto-empty-body", "proto-inline-depth".
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "parser/diagnostic.h"
#include "parser/scene.h"

namespace hanim::parser {

struct InlineReport {
  int instances = 0;                      // instances replaced by their body
  std::vector<std::string> protos;        // the PROTO names inlined, in first-use order
  std::vector<std::string> declsRemoved;  // declarations removed (no instance left)
};

// Inlines every PROTO / resolved EXTERNPROTO instance of the scene (see above).
InlineReport inlineProtoInstances(Scene& scene, Diagnostics& diagnostics);

// A deep copy of `node` and everything below it; nodes shared inside the copied graph (USE)
// stay shared in the copy. `copies` maps originals to copies (and may be pre-filled).
NodePtr cloneNode(const NodePtr& node, std::unordered_map<const Node*, NodePtr>& copies);

}  // namespace hanim::parser
