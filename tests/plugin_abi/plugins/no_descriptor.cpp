// A shared object that is not a c3to plugin.
extern "C" int some_function() { return 42; }
