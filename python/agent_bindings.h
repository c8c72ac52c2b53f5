#pragma once
// The agents and the evaluation protocol from Python: avt.load_agent and avt.evaluate.
#include <pybind11/pybind11.h>

namespace avt {

void bind_agents(pybind11::module_& m);

}  // namespace avt
