// SPDX-License-Identifier: MIT
#pragma once

// An opening's JSON object, {"type": "door"|"window", "wall", "offset", "width", "bottom", "top"},
// shared by room.json (sim::Opening, the truth) and layout.json (layout::OpeningEstimate, the
// result): the two types hold the same fields under the same names. For io/*.cc only.

#include "omnihouse/io/json_fields.h"

namespace omnihouse::io {

// Reads the six fields into *o (the caller checks the wall index against its walls and calls
// f.Finish()).
template <typename Opening>
void ReadOpeningFields(ObjectFields& f, Opening* o) {
  int type = 0;
  if (f.Choice("type", {"door", "window"}, &type)) o->type = type == 0 ? Opening::Type::kDoor : Opening::Type::kWindow;
  f.Int("wall", &o->wall);
  f.Number("offset", &o->offset_cm);
  f.Number("width", &o->width_cm);
  f.Number("bottom", &o->bottom_cm);
  f.Number("top", &o->top_cm);
}

template <typename Opening>
Json OpeningJson(const Opening& o) {
  return {{"type", o.type == Opening::Type::kDoor ? "door" : "window"},
          {"wall", o.wall},
          {"offset", o.offset_cm},
          {"width", o.width_cm},
          {"bottom", o.bottom_cm},
          {"top", o.top_cm}};
}

}  // namespace omnihouse::io
