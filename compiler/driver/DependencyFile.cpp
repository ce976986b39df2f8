#include "DependencyFile.h"

#include <llvm/ADT/SmallString.h>
#include <llvm/ADT/StringSet.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/Path.h>
#include <llvm/Support/raw_ostream.h>

#include <algorithm>

namespace trax::driver {

namespace {

// The target a shared file's parts are written under (replaced when merging).
constexpr const char *partTarget = "trax-cc-dependencies";

std::string replaceExtension(llvm::StringRef path, llvm::StringRef ext) {
  llvm::SmallString<128> result(path);
  llvm::sys::path::replace_extension(result, ext);
  return std::string(result);
}

// `<input's name without extension>.<ext>` in the current directory, as clang
// names an output when there is no -o ("-" for standard input stays "-").
std::string besideCwd(llvm::StringRef input, llvm::StringRef ext) {
  return replaceExtension(llvm::sys::path::filename(input), ext);
}

// The file names of a Make rule's prerequisites as clang writes them (spaces
// escaped with backslashes, '#' as "\#", '$' as "$$", lines continued with a
// backslash).
std::vector<std::string> parsePrerequisites(llvm::StringRef text) {
  std::vector<std::string> names;
  std::string current;
  auto flush = [&] {
    if (!current.empty())
      names.push_back(std::move(current));
    current.clear();
  };
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '\\') {
      size_t run = 0;
      while (i + run < text.size() && text[i + run] == '\\')
        ++run;
      char next = i + run < text.size() ? text[i + run] : '\0';
      if (next == ' ' || next == '\t') {
        current.append(run / 2, '\\');
        if (run % 2) {
          current += next; // an escaped space is part of the name
          i += run;
        } else {
          i += run - 1; // the space itself separates names
        }
      } else if (next == '\n' && run == 1) {
        flush(); // a continued line
        i += 1;
      } else if (next == '#' && run == 1) {
        current += '#';
        i += 1;
      } else {
        current.append(run, '\\');
        i += run - 1;
      }
    } else if (c == '$' && i + 1 < text.size() && text[i + 1] == '$') {
      current += '$';
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      flush();
    } else {
      current += c;
    }
  }
  flush();
  return names;
}

} // namespace

DependencyFiles::DependencyFiles(const Options &options,
                                 const std::vector<size_t> &sources)
    : options_(options) {
  const DependencyOptions &deps = options.dependencies;
  if (!deps.enabled)
    return;
  // clang's names: -MF, else -o with .d, else <input>.d here; the target is
  // -MT/-MQ, else -o, else <input>.o. A link's sources with one -o share its
  // file (clang lets each overwrite the last; trax-cc lists them all).
  for (size_t index : sources) {
    const std::string &input = options.inputs[index];
    std::string file = !deps.file.empty() ? deps.file
                       : !options.output.empty()
                           ? replaceExtension(options.output, "d")
                           : besideCwd(input, "d");
    std::vector<std::string> targets = deps.targets;
    if (targets.empty())
      targets.push_back(quoteMakeTarget(
          options.output.empty() ? besideCwd(input, "o") : options.output));
    files_[file].push_back(Part{index, targets, ""});
  }
}

std::vector<std::string> DependencyFiles::frontEndArgs(size_t index) {
  for (auto &[file, parts] : files_) {
    for (Part &part : parts) {
      if (part.input != index)
        continue;
      std::vector<std::string> args = {
          options_.dependencies.systemHeaders ? "-MD" : "-MMD", "-MF"};
      if (parts.size() == 1) {
        // The front end writes the file itself, exactly as clang would.
        args.push_back(file);
        for (const std::string &target : part.targets)
          args.insert(args.end(), {"-MT", target});
        if (options_.dependencies.phonyTargets)
          args.push_back("-MP");
        return args;
      }
      llvm::SmallString<128> temporary;
      if (auto ec = llvm::sys::fs::createTemporaryFile("trax-cc-deps", "d",
                                                       temporary)) {
        llvm::errs() << "trax-cc: error: cannot create a temporary file: "
                     << ec.message() << "\n";
        return {};
      }
      temporaries_.push_back(std::make_unique<llvm::FileRemover>(temporary));
      part.temporary = std::string(temporary);
      args.insert(args.end(), {part.temporary, "-MT", partTarget});
      return args;
    }
  }
  return {};
}

bool DependencyFiles::finish() {
  for (const auto &[file, parts] : files_) {
    if (parts.size() == 1)
      continue;
    // One rule per distinct target list (one for a link), each listing every
    // prerequisite once, in the order the front ends saw them.
    std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>>
        rules;
    llvm::StringSet<> inputs;
    for (const Part &part : parts) {
      auto text = llvm::MemoryBuffer::getFile(part.temporary);
      llvm::StringRef body = text ? (*text)->getBuffer() : "";
      if (!text || !body.consume_front(std::string(partTarget) + ":")) {
        llvm::errs() << "trax-cc: error: the front end wrote no dependencies "
                        "for '"
                     << options_.inputs[part.input] << "'\n";
        return false;
      }
      std::vector<std::string> names = parsePrerequisites(body);
      if (!names.empty())
        inputs.insert(names.front()); // the source itself
      auto rule = std::find_if(rules.begin(), rules.end(), [&](auto &r) {
        return r.first == part.targets;
      });
      if (rule == rules.end()) {
        rules.emplace_back(part.targets, std::vector<std::string>());
        rule = rules.end() - 1;
      }
      for (std::string &name : names)
        if (std::find(rule->second.begin(), rule->second.end(), name) ==
            rule->second.end())
          rule->second.push_back(std::move(name));
    }
    std::error_code ec;
    llvm::raw_fd_ostream out(file, ec, llvm::sys::fs::OF_Text);
    if (ec) {
      llvm::errs() << "trax-cc: error: cannot write '" << file
                   << "': " << ec.message() << "\n";
      return false;
    }
    std::vector<std::string> headers; // for -MP, each once
    for (const auto &[targets, names] : rules) {
      for (size_t i = 0; i < targets.size(); ++i)
        out << (i ? " " : "") << targets[i];
      out << ':';
      for (const std::string &name : names) {
        out << " \\\n  " << quoteMakeTarget(name);
        if (!inputs.contains(name) &&
            std::find(headers.begin(), headers.end(), name) == headers.end())
          headers.push_back(name);
      }
      out << '\n';
    }
    if (options_.dependencies.phonyTargets)
      for (const std::string &header : headers)
        out << quoteMakeTarget(header) << ":\n";
  }
  return true;
}

} // namespace trax::driver
