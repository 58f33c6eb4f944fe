#include <CppUTest/CommandLineTestRunner.h>
#include <CppUTest/MemoryLeakWarningPlugin.h>

// The server's threads allocate while a test runs (and free after it): CppUTest's
// per-test leak count would blame the test. Leaks are LeakSanitizer's job (asan preset).
int main(int argc, char** argv) {
    MemoryLeakWarningPlugin::turnOffNewDeleteOverloads();
    return CommandLineTestRunner::RunAllTests(argc, argv);
}
