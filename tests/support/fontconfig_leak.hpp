// For a test program that draws figures with text: Cairo's toy text API loads fontconfig's
// configuration once and keeps it for the life of the process, which LeakSanitizer reports as a
// leak. Not ours: suppressed (the function is read only under LSan). Include it once per test
// program (it defines the function).
#pragma once

extern "C" const char* __lsan_default_suppressions() {
    return "leak:libfontconfig.so\n";
}
