#include "plugin/elf_image.hpp"

#include <elf.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "gustwb/error.hpp"

namespace gustwb {

namespace {

#if defined(__x86_64__)
constexpr Elf64_Half kMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr Elf64_Half kMachine = EM_AARCH64;
#else
constexpr Elf64_Half kMachine = EM_NONE;  // not checked
#endif

}  // namespace

void checkElfImage(const std::filesystem::path& file) {
  auto fail = [&](const std::string& why) {
    throw Error("cannot load plugin library '" + file.string() + "': " + why);
  };
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) fail("cannot read its size (" + ec.message() + ")");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail("cannot open it");
  Elf64_Ehdr h{};
  if (size < sizeof h || !in.read(reinterpret_cast<char*>(&h), sizeof h))
    fail("not a shared library: " + std::to_string(size) + " bytes, shorter than an ELF header");
  if (std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0)
    fail("not a shared library: the file does not start with the ELF magic number");
  if (h.e_ident[EI_CLASS] != ELFCLASS64) fail("not a 64-bit ELF file");
  const bool little = h.e_ident[EI_DATA] == ELFDATA2LSB;
  if (little != (__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__))
    fail("an ELF file of the other byte order");
  if (h.e_type != ET_DYN)
    fail("an ELF file, but not a shared object (e_type " + std::to_string(h.e_type) + ")");
  if (kMachine != EM_NONE && h.e_machine != kMachine)
    fail("a shared object for another machine (e_machine " + std::to_string(h.e_machine) + ")");
  auto within = [&](std::uint64_t offset, std::uint64_t count, std::uint64_t each) {
    return offset <= size && count <= (size - offset) / (each ? each : 1);
  };
  if (h.e_phentsize != sizeof(Elf64_Phdr) || !within(h.e_phoff, h.e_phnum, h.e_phentsize))
    fail("damaged or truncated: its program headers (" + std::to_string(h.e_phnum) + " at byte " +
         std::to_string(h.e_phoff) + ") lie beyond its " + std::to_string(size) + " bytes");
  if (h.e_shnum != 0 && !within(h.e_shoff, h.e_shnum, h.e_shentsize))
    fail("damaged or truncated: its section headers (" + std::to_string(h.e_shnum) + " at byte " +
         std::to_string(h.e_shoff) + ") lie beyond its " + std::to_string(size) + " bytes");
  std::vector<Elf64_Phdr> ph(h.e_phnum);
  in.seekg(std::streamoff(h.e_phoff));
  if (!in.read(reinterpret_cast<char*>(ph.data()), std::streamsize(ph.size() * sizeof(Elf64_Phdr))))
    fail("cannot read its program headers");
  for (std::size_t n = 0; n < ph.size(); ++n)
    if (ph[n].p_type == PT_LOAD && !within(ph[n].p_offset, ph[n].p_filesz, 1))
      fail("damaged or truncated: its loadable segment " + std::to_string(n + 1) +
           " ends at byte " + std::to_string(ph[n].p_offset + ph[n].p_filesz) + ", beyond its " +
           std::to_string(size) + " bytes");
}

}  // namespace gustwb
