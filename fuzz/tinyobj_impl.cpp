// tinyobjloader compiled from its header (the Debian package ships the implementation in
// tiny_obj_loader.h), so that the fuzz build instruments it like our own code: coverage guides
// the fuzzer through the OBJ parser and AddressSanitizer checks its accesses. Same source and
// options (float reals) as the packaged libtinyobjloader.so that the normal build links.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
