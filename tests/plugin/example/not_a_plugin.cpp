// A shared library without the xefg entry points: loading it must fail with a clear message.
extern "C" int some_function() {
  return 42;
}
