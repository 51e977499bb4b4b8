#include "homesight/value.h"

namespace homesight {

void Value::check(const char* wanted) const {
  if (!data_) throw internal_error(std::string("empty value where a ") + wanted + " was expected");
  if (std::strcmp(type_, wanted) != 0) throw internal_error(std::string("value is a ") + type_ + ", not a " + wanted);
}

}  // namespace homesight
