// Play files: any text is either loaded as a play whose expressions evaluate, or refused
// with errors that each name a position in the file; nothing in between, no crash.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rd/soccer/facts.hpp"
#include "rd/soccer/playbook.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    rd::soccer::Playbook book;
    rd::soccer::parse_play(text, "fuzz.toml", book);
    if (book.plays.size() + (book.errors.empty() ? 0 : 1) != 1) std::abort();  // a play, or errors
    for (const auto& e : book.errors) {
        if (e.message.empty() || e.where.file != "fuzz.toml") std::abort();
    }
    rd::soccer::FactValues values{};
    // Facts as the engine gives them: bools are 0 or 1, numbers anything.
    const auto symbols = rd::soccer::fact_symbols().symbols();
    for (std::size_t i = 0; i < values.size(); ++i) {
        values[i] = symbols[i].type == rd::soccer::ValueType::Bool ? static_cast<double>(i % 2)
                                                                   : static_cast<double>(i % 7) * 0.75 - 2.0;
    }
    for (const rd::soccer::Play& p : book.plays) {
        if (p.requirement.type() != rd::soccer::ValueType::Bool) std::abort();
        const double r = p.requirement.evaluate(values);
        if (r != 0.0 && r != 1.0) std::abort();  // a bool expression yields 0 or 1
        if (p.score) (void)p.score->evaluate(values);
        if (p.roles.size() > rd::soccer::kMaxRolesPerPlay) std::abort();
    }
    return 0;
}
