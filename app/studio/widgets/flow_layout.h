#pragma once
// Rows of small widgets that wrap to the next line when the panel is narrow.
namespace avt {

// Call between two widgets: the next one stays on this line if `next_width_px` still fits.
void flow_next(float next_width_px);
// Width of a radio button or checkbox with this label, for flow_next.
float toggle_width(const char* label);

}  // namespace avt
