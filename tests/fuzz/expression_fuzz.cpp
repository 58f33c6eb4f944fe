// Requirement expressions: compile any text as bool and as number; what compiles has the
// type asked for, evaluates without touching memory it should not, and a bool gives 0 or 1.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rd/soccer/expression.hpp"
#include "rd/soccer/facts.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    rd::soccer::FactValues values{};
    // Facts as the engine gives them: bools are 0 or 1, numbers anything.
    const auto symbols = rd::soccer::fact_symbols().symbols();
    for (std::size_t i = 0; i < values.size(); ++i) {
        values[i] = symbols[i].type == rd::soccer::ValueType::Bool ? static_cast<double>(i % 2)
                                                                   : static_cast<double>(i % 7) * 0.75 - 2.0;
    }
    for (const auto type : {rd::soccer::ValueType::Bool, rd::soccer::ValueType::Number}) {
        auto e = rd::soccer::Expression::compile(text, type, rd::soccer::fact_symbols());
        if (!e) {
            if (e.error() > text.size() || e.message().empty()) std::abort();
            continue;
        }
        if (e.value().type() != type) std::abort();
        const double v = e.value().evaluate(values);
        if (type == rd::soccer::ValueType::Bool && v != 0.0 && v != 1.0) std::abort();
    }
    return 0;
}
