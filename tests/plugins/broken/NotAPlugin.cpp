// A shared library that is not a plug-in at all.
extern "C" int inet_not_a_plugin_answer() { return 42; }
