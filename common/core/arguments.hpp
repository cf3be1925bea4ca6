// A program's command line: its options, flags and positional arguments, declared and then parsed.
// CLI11 does the work, behind this plain interface: CLI11 is header-only, and each of the seven
// programs that included it spent 5 to 10 s compiling it (GCC 12); here it is compiled once.
//
//   shadelab::Arguments args("Render a view", "golden_check");
//   args.option("--view", view, "View file").required();
//   args.flag("--bless", bless, "Write the render as the new golden image");
//   if (const auto done = args.parse(argc, argv)) return *done;  // --help, or a usage error
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

class Arguments {
 public:
  // What option() and flag() return, to say more about the option they declared.
  class Option {
   public:
    Option& required();
    Option& show_default();              // the value it starts with, in --help
    Option& range(long low, long high);  // a whole number within [low, high]
    Option& one_of(const std::vector<std::string>& choices);
    Option& hide();                    // left out of --help
    [[nodiscard]] bool given() const;  // it was on the command line

   private:
    friend class Arguments;
    struct Impl;
    explicit Option(Impl* impl) : impl_(impl) {}
    Impl* impl_;
  };

  // `name` is how --help and error messages call the program.
  Arguments(const std::string& description, const std::string& name);
  ~Arguments();
  Arguments(const Arguments&) = delete;
  Arguments& operator=(const Arguments&) = delete;

  // `names`: "--size", "-j,--jobs", or a plain word for a positional argument ("chapters").
  Option option(const std::string& names, std::string& value, const std::string& help = {});
  Option option(const std::string& names, std::filesystem::path& value,
                const std::string& help = {});
  Option option(const std::string& names, int& value, const std::string& help = {});
  Option option(const std::string& names, double& value, const std::string& help = {});
  Option option(const std::string& names, std::vector<std::string>& values,
                const std::string& help = {});
  Option flag(const std::string& names, bool& value, const std::string& help);

  // A subcommand ("image_check finite FILE"), with options of its own; exactly one must be given
  // once a program declares any.
  Arguments& subcommand(const std::string& name, const std::string& description);
  [[nodiscard]] bool chosen() const;  // this subcommand was the one on the command line

  void footer(const std::string& text);  // printed at the end of --help
  [[nodiscard]] std::string help() const;

  // Parses argv. Returns nothing when the program should go on; otherwise --help was asked for
  // (the help is printed, the result is 0) or the command line is wrong (the message is printed
  // on stderr, the result is 2).
  [[nodiscard]] std::optional<int> parse(int argc, char** argv);
  // The same, for a program that reports usage errors itself: throws UsageError with the
  // message and a pointer to --help; returns false when --help was printed.
  bool parse_or_throw(int argc, char** argv);

 private:
  struct Impl;
  explicit Arguments(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace shadelab
