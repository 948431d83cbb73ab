#pragma once
// A check of an OpenEXR file's headers before OpenImageIO opens it. OpenEXR 3.1 (Debian 12)
// allocates each attribute at the size its header declares before reading it: a 1 KB file whose
// string attribute claims 1.9 GB made the image fuzzer's reader take 2 GB and 16 s. Every
// attribute's declared size must fit in what is left of the file, and the data window must be
// within what stylc decodes (stylc::image::kMaxWidth x kMaxHeight), since OpenEXR sizes its
// buffers from it when the file is opened; so are tiles, at most 2^22 pixels each.
#include <string>

namespace stylc::image {

// "" when `path` is not an OpenEXR file, or when every header's attributes fit in the file;
// else what is wrong ("attribute 'Software' claims 1929379971 bytes; 1001 are left").
std::string exr_header_problem(const std::string& path);

}  // namespace stylc::image
