#include "common/core/arguments.hpp"

#include <CLI/CLI.hpp>

#include <deque>
#include <iostream>

#include "common/core/error.hpp"

namespace shadelab {

struct Arguments::Option::Impl {
  CLI::Option* option;
};

struct Arguments::Impl {
  std::unique_ptr<CLI::App> owned;  // the program's; a subcommand's app belongs to its parent
  CLI::App* app = nullptr;
  std::deque<Option::Impl> options;  // a deque: Option keeps pointers into it
  std::vector<std::unique_ptr<Arguments>> subcommands;

  Option add(CLI::Option* option) {
    options.push_back({option});
    return Option(&options.back());
  }
};

Arguments::Option& Arguments::Option::required() {
  impl_->option->required();
  return *this;
}

Arguments::Option& Arguments::Option::show_default() {
  impl_->option->capture_default_str();
  return *this;
}

Arguments::Option& Arguments::Option::range(long low, long high) {
  impl_->option->check(CLI::Range(low, high));
  return *this;
}

Arguments::Option& Arguments::Option::one_of(const std::vector<std::string>& choices) {
  impl_->option->check(CLI::IsMember(choices));
  return *this;
}

Arguments::Option& Arguments::Option::hide() {
  impl_->option->group("");
  return *this;
}

bool Arguments::Option::given() const {
  return impl_->option->count() > 0;
}

Arguments::Arguments(const std::string& description, const std::string& name)
    : impl_(std::make_unique<Impl>()) {
  impl_->owned = std::make_unique<CLI::App>(description, name);
  impl_->app = impl_->owned.get();
}

Arguments::Arguments(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Arguments::~Arguments() = default;

Arguments::Option Arguments::option(const std::string& names, std::string& value,
                                    const std::string& help) {
  return impl_->add(impl_->app->add_option(names, value, help));
}

Arguments::Option Arguments::option(const std::string& names, std::filesystem::path& value,
                                    const std::string& help) {
  return impl_->add(impl_->app->add_option(names, value, help));
}

Arguments::Option Arguments::option(const std::string& names, int& value, const std::string& help) {
  return impl_->add(impl_->app->add_option(names, value, help));
}

Arguments::Option Arguments::option(const std::string& names, double& value,
                                    const std::string& help) {
  return impl_->add(impl_->app->add_option(names, value, help));
}

Arguments::Option Arguments::option(const std::string& names, std::vector<std::string>& values,
                                    const std::string& help) {
  return impl_->add(impl_->app->add_option(names, values, help));
}

Arguments::Option Arguments::flag(const std::string& names, bool& value, const std::string& help) {
  return impl_->add(impl_->app->add_flag(names, value, help));
}

Arguments& Arguments::subcommand(const std::string& name, const std::string& description) {
  auto impl = std::make_unique<Impl>();
  impl->app = impl_->app->add_subcommand(name, description);
  impl_->app->require_subcommand(1);
  impl_->subcommands.push_back(std::unique_ptr<Arguments>(new Arguments(std::move(impl))));
  return *impl_->subcommands.back();
}

bool Arguments::chosen() const {
  return impl_->app->parsed();
}

void Arguments::footer(const std::string& text) {
  impl_->app->footer(text);
}

std::string Arguments::help() const {
  return impl_->app->help();
}

std::optional<int> Arguments::parse(int argc, char** argv) {
  try {
    impl_->app->parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::CallForHelp&) {
    std::cout << impl_->app->help();
    return kExitSuccess;
  } catch (const CLI::ParseError& error) {
    const std::string name = impl_->app->get_name();
    std::cerr << name << ": " << error.what() << " (see " << name << " --help)\n";
    return kExitUsage;
  }
}

bool Arguments::parse_or_throw(int argc, char** argv) {
  try {
    impl_->app->parse(argc, argv);
    return true;
  } catch (const CLI::CallForHelp&) {
    std::cout << impl_->app->help();
    return false;
  } catch (const CLI::ParseError& error) {
    throw UsageError(std::string(error.what()) + " (see " + impl_->app->get_name() + " --help)");
  }
}

}  // namespace shadelab
