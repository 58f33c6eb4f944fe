#include "rd/codec/param_specs.hpp"

namespace rd::codec {

const char* to_string(ParamFlag flag) {
    switch (flag) {
        case ParamFlag::ReadOnly: return "read-only";
        case ParamFlag::Persisted: return "persisted";
        case ParamFlag::Integer: return "integer";
        case ParamFlag::Count: break;
    }
    return "?";
}

}  // namespace rd::codec
