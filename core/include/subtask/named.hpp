// The enums configs and front ends name (the task, the null-space law, the integrator, a run's
// mode): each has a NAME_name() and a NAME_named() made with value_named().
#pragma once

#include <initializer_list>
#include <string>

namespace subtask {

// The value among `all` whose name_of() is `name`, into `out`; false (and `out` unchanged) if
// none.
template <typename E>
bool value_named(const std::string& name, std::initializer_list<E> all, const char* (*name_of)(E), E& out) {
  for (const E e : all) {
    if (name == name_of(e)) {
      out = e;
      return true;
    }
  }
  return false;
}

}  // namespace subtask
