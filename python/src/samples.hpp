// IDL samples as Python dicts, through the IDL text (no generated code): what a Participant's
// readers return and its writers take.
#pragma once

#include <string>
#include <vector>

#include "bindings.hpp"
#include "subtask/recording/cdr_decoder.hpp"

namespace subtask::python {

// The project's IDL struct named `type_name` ("subtask::msg::JointState").
const recording::IdlStruct& idl_type(const std::string& type_name);

// One entry per field; sequences of reals as float64 arrays.
py::dict to_dict(const recording::IdlStruct& type, const std::vector<recording::IdlValue>& values);

// The values of `type`'s fields from keyword arguments named as in the IDL: ints, reals (finite
// or not: receivers check), bools, str, 1-D array-likes of reals, lists of str; a field left
// out is zero, false or empty. ValueError naming `topic`.field for a value that does not fit,
// or for a keyword that names no field.
std::vector<recording::IdlValue> from_kwargs(const recording::IdlStruct& type, const py::kwargs& fields,
                                             const std::string& topic);

}  // namespace subtask::python
