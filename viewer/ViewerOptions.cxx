// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's command line: walks argv, reads each option's values with checked
// conversions (strtod / strtol, the whole text, within the option's range).
#include "ViewerOptions.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace springblend_viewer
{
namespace
{

void PrintUsage()
{
  std::cerr << "usage: springblend-viewer SOURCE TARGET... [--obstacle sphere|FILE] [--alpha A]\n"
               "                          [--screenshot OUT.png] [--size W H] "
               "[--drag-benchmark N]\n";
}

/// A fault in the command line: what to say, and the exit code (2 prints the usage too).
struct OptionError
{
  std::string Message;
  int ExitCode;
};

/// The arguments after the program name, read from left to right.
class Arguments
{
public:
  Arguments(int argc, char* argv[])
    : Count(argc)
    , Values(argv)
  {
  }

  bool AtEnd() const { return this->Next >= this->Count; }
  int Left() const { return this->Count - this->Next; }

  std::string Take() { return this->Values[this->Next++]; }

  /// The text after `option`.
  std::string Text(const std::string& option)
  {
    if (this->AtEnd())
    {
      throw OptionError{ option + " expects a value", 2 };
    }
    return this->Take();
  }

  /// The number after `option`, which must lie in [low, high].
  double Number(const std::string& option, double low, double high)
  {
    const std::string text = this->Text(option);
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
    {
      throw OptionError{ option + " expects a number, got '" + text + "'", 1 };
    }
    if (value < low || value > high)
    {
      std::ostringstream message;
      message << option << " expects a number in [" << low << ", " << high << "], got '" << text
              << "'";
      throw OptionError{ message.str(), 1 };
    }
    return value;
  }

  /// The integer after `option`, which must lie in [low, high].
  int Integer(const std::string& option, int low, int high)
  {
    const std::string text = this->Text(option);
    errno = 0;
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0' || errno == ERANGE)
    {
      throw OptionError{ option + " expects an integer, got '" + text + "'", 1 };
    }
    if (value < low || value > high)
    {
      throw OptionError{ option + " expects an integer in [" + std::to_string(low) + ", " +
          std::to_string(high) + "], got '" + text + "'",
        1 };
    }
    return static_cast<int>(value);
  }

private:
  int Count;
  char** Values;
  int Next = 1;
};

void Parse(Arguments& arguments, ViewerOptions& options)
{
  while (!arguments.AtEnd())
  {
    const std::string arg = arguments.Take();
    if (arg == "--obstacle")
    {
      options.Obstacle = arguments.Text(arg);
    }
    else if (arg == "--alpha")
    {
      options.Alpha = arguments.Number(arg, -0.5, 1.5);
    }
    else if (arg == "--screenshot")
    {
      options.Screenshot = arguments.Text(arg);
    }
    else if (arg == "--size")
    {
      if (arguments.Left() < 2)
      {
        throw OptionError{ "--size expects two values, W H", 2 };
      }
      options.Width = arguments.Integer(arg, 1, 16384);
      options.Height = arguments.Integer(arg, 1, 16384);
    }
    else if (arg == "--drag-benchmark")
    {
      options.DragBenchmarkFrames = arguments.Integer(arg, 1, 1000000);
    }
    else if (arg == "-h" || arg == "--help")
    {
      throw OptionError{ "", 2 };
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      throw OptionError{ "unknown option '" + arg + "'", 2 };
    }
    else
    {
      options.Files.push_back(arg);
    }
  }
  if (options.Files.size() < 2)
  {
    throw OptionError{ "needs a SOURCE and at least one TARGET surface", 2 };
  }
}

} // namespace

bool ParseViewerOptions(int argc, char* argv[], ViewerOptions& options, int& exitCode)
{
  Arguments arguments(argc, argv);
  try
  {
    Parse(arguments, options);
  }
  catch (const OptionError& error)
  {
    if (!error.Message.empty())
    {
      std::cerr << "springblend-viewer: error: " << error.Message << "\n";
    }
    if (error.ExitCode == 2)
    {
      PrintUsage();
    }
    exitCode = error.ExitCode;
    return false;
  }
  return true;
}

} // namespace springblend_viewer
