// Part of the test programs that draw figures with text (tests/CMakeLists.txt): Cairo's toy
// text API loads fontconfig's configuration once and keeps it for the life of the process,
// which LeakSanitizer reports as a leak. Not ours: suppressed (the function is read only under
// LSan). One definition per program, so it is a source of the program, not a header.
extern "C" const char* __lsan_default_suppressions();

extern "C" const char* __lsan_default_suppressions() {
    return "leak:libfontconfig.so\n";
}
