// svg_object_batches.h: small documents that each hold a few raised objects, for drawing one
// object at a time.
//
// librsvg draws one element of a document (rsvg_handle_render_layer) at a cost that grows with
// the whole document, so drawing each of N objects from the full document cost N x N. A batch
// document keeps what drawing its objects can need and nothing else: the root (its viewport),
// the batch's objects whole, the ancestors of either as empty shells (their transforms,
// styles, clips and opacities), and every element that anything references (gradients,
// patterns, clip paths, <use> targets, by url(#id) or href) or that renders nowhere by itself
// (defs, style sheets, symbols...). An object draws the same from its batch as from the full
// document, except under CSS selectors that count siblings, which lose the siblings removed.
#pragma once

#include <libxml/tree.h>

#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

namespace dlls {

// How `objects` (raised elements of a document, in document order) are batched: what every batch
// shares and how many objects each holds. One plan serves every variant of the document (the
// art and the shapes), so an object is in the same batch in each.
struct SvgBatchPlan {
    std::unordered_map<const xmlNode *, size_t> order;  // preorder index of every element
    std::vector<xmlNode *> shared;                      // outermost shared elements, in order
    size_t objectsPerBatch = 1;                         // object k is in batch k / this
};
SvgBatchPlan planObjectBatches(xmlDoc *doc, const std::vector<xmlNode *> &objects);

struct SvgObjectBatches {
    size_t objectsPerBatch = 1;  // object k is in batch k / objectsPerBatch
    std::vector<std::string> documents;
};

// The batches of `plan`, serialized from `doc` as it is now (its elements those the plan was
// made from). Throws Error(OutOfMemory).
SvgObjectBatches batchObjects(xmlDoc *doc, const std::vector<xmlNode *> &objects,
                              const SvgBatchPlan &plan);

}  // namespace dlls
