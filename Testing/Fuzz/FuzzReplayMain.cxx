// SPDX-License-Identifier: BSD-3-Clause
// Replays inputs through a fuzz target's LLVMFuzzerTestOneInput without
// libFuzzer (normal and sanitizer builds): each argument is a file or a
// folder whose files are replayed in name order. Fails when an argument does
// not exist or no input was found; a broken invariant aborts.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char* argv[])
{
  namespace fs = std::filesystem;
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i)
  {
    const fs::path path(argv[i]);
    std::error_code ec;
    if (fs::is_directory(path, ec))
    {
      std::vector<fs::path> files;
      for (const auto& entry : fs::directory_iterator(path))
      {
        if (entry.is_regular_file())
        {
          files.push_back(entry.path());
        }
      }
      std::sort(files.begin(), files.end());
      inputs.insert(inputs.end(), files.begin(), files.end());
    }
    else if (fs::is_regular_file(path, ec))
    {
      inputs.push_back(path);
    }
    else
    {
      std::fprintf(stderr, "no such file or folder: %s\n", argv[i]);
      return 1;
    }
  }
  if (inputs.empty())
  {
    std::fprintf(stderr, "no inputs to replay (usage: %s FILE_OR_FOLDER...)\n", argv[0]);
    return 1;
  }
  for (const fs::path& path : inputs)
  {
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
      std::fprintf(stderr, "cannot read %s\n", path.c_str());
      return 1;
    }
    const std::vector<char> bytes(
      (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::printf("replaying %s (%zu bytes)\n", path.c_str(), bytes.size());
    std::fflush(stdout);
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("replayed %zu inputs\n", inputs.size());
  return 0;
}
