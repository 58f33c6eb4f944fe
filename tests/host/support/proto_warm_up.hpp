#pragma once
// Protobuf builds a message type's tables lazily on first use and keeps them for the
// process lifetime; CppUTest's per-test leak check would report that as a leak in
// whichever test parsed first. A suite's runner warms each type up before the tests.

namespace rd::test {

template <typename Message>
void proto_warm_up() {
    Message m;
    (void)m.ParsePartialFromString(m.SerializePartialAsString());
    (void)m.DebugString();
}

}  // namespace rd::test
