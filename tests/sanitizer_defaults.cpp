// Built into the test binary and the soilbin executable when sanitizing (SOILBIN_SANITIZE), so
// that every sanitized process, the runs the tests start included, has these settings without
// depending on its environment.
//
// LeakSanitizer: what the GL driver (Mesa's llvmpipe under OSMesa), LLVM's JIT and the font
// stack keep until exit on purpose. Our own code is not suppressed.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa\n"
         "leak:libgallium\n"
         "leak:libLLVM\n"
         "leak:libglapi\n"
         "leak:libfontconfig\n"
         "leak:libpixman\n"
         "leak:libcairo\n"
         "leak:libfreetype\n";
}

extern "C" const char* __ubsan_default_options() { return "print_stacktrace=1"; }
