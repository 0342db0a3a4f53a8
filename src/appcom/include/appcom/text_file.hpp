// A small file's whole text, for the files the programs are given by name
// (asnd's configuration, an asnr script, the shared secret).
#pragma once

#include <string>

namespace appcom {

// Reads the file at path into text. False with why (the reason alone, as
// "No such file or directory" or "it is a directory") when it cannot: a
// folder would open as a stream and read as an empty file.
bool read_text_file(const std::string& path, std::string& text, std::string& why);

}  // namespace appcom
