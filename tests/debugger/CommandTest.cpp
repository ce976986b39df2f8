// The debugger's command parser: gdb's names and abbreviations, arguments, and one clear
// error for everything else.
#include "trax/debugger/Command.h"

#include <gtest/gtest.h>

using namespace trax::debugger;

TEST(DebuggerCommand, NamesAndAbbreviations) {
  EXPECT_EQ(parseCommand("b loop.cpp:11").kind, CommandKind::Break);
  EXPECT_EQ(parseCommand("break loop.cpp:11").argument, "loop.cpp:11");
  EXPECT_EQ(parseCommand("c").kind, CommandKind::Continue);
  EXPECT_EQ(parseCommand("cont").kind, CommandKind::Continue);
  EXPECT_EQ(parseCommand("s").kind, CommandKind::Step);
  EXPECT_EQ(parseCommand("n").kind, CommandKind::Next);
  EXPECT_EQ(parseCommand("si").kind, CommandKind::Stepi);
  EXPECT_EQ(parseCommand("stepi 3").count, 3u);
  EXPECT_EQ(parseCommand("bt").kind, CommandKind::Backtrace);
  EXPECT_EQ(parseCommand("where").kind, CommandKind::Backtrace);
  EXPECT_EQ(parseCommand("fin").kind, CommandKind::Finish);
  EXPECT_EQ(parseCommand("i r").kind, CommandKind::InfoRegisters);
  EXPECT_EQ(parseCommand("info registers sp").argument, "sp");
  EXPECT_EQ(parseCommand("info locals").kind, CommandKind::InfoLocals);
  EXPECT_EQ(parseCommand("info threads").kind, CommandKind::InfoThreads);
  EXPECT_EQ(parseCommand("q").kind, CommandKind::Quit);
  EXPECT_EQ(parseCommand("   ").kind, CommandKind::Empty);
  EXPECT_EQ(parseCommand("# a comment").kind, CommandKind::Empty);
}

TEST(DebuggerCommand, Arguments) {
  Command p = parseCommand("p/x total");
  EXPECT_EQ(p.kind, CommandKind::Print);
  EXPECT_EQ(p.format, 'x');
  EXPECT_EQ(p.argument, "total");
  Command x = parseCommand("x/8f local:0xff00");
  EXPECT_EQ(x.kind, CommandKind::Examine);
  EXPECT_EQ(x.count, 8u);
  EXPECT_EQ(x.format, 'f');
  EXPECT_EQ(x.space, MemorySpace::Local);
  EXPECT_EQ(x.address, 0xff00u);
  Command w = parseCommand("watch global:41");
  EXPECT_EQ(w.space, MemorySpace::Global);
  EXPECT_EQ(w.address, 41u);
  Command t = parseCommand("thread 7");
  EXPECT_TRUE(t.hasNumber);
  EXPECT_EQ(t.number, 7u);
  EXPECT_FALSE(parseCommand("thread").hasNumber);
  EXPECT_FALSE(parseCommand("delete").hasNumber);
}

TEST(DebuggerCommand, ErrorsSayWhatIsWrong) {
  auto error = [](const char *line) {
    try {
      parseCommand(line);
    } catch (const CommandError &e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error("frobnicate"), "unknown command \"frobnicate\" (try help)");
  EXPECT_EQ(error("break"), "break needs a location: FILE:LINE, LINE, FUNCTION or *ADDRESS");
  EXPECT_EQ(error("x/4 12"), "expected SPACE:ADDRESS (global:41, local:0xff00), not \"12\"");
  EXPECT_EQ(error("x/4 global:zz"), "the address must be a number, not \"zz\"");
  EXPECT_EQ(error("x/4 global:0x100000000"),
            "the address 100000000 is too large (at most 4294967295)");
  EXPECT_EQ(error("step 0"), "the count must be at least 1");
  EXPECT_EQ(error("p/4x v"), "print takes a format letter after '/', not a count");
  EXPECT_EQ(error("continue/x"), "continue takes no /FORMAT");
  EXPECT_EQ(error("info"), "info needs a subcommand (registers, locals, args, breakpoints, "
                           "threads, frame)");
  EXPECT_EQ(error("quit now"), "quit takes no argument (got \"now\")");
  // Control characters and long junk are quoted safely.
  std::string junk(300, '\x01');
  EXPECT_NE(error(junk.c_str()).find("..."), std::string::npos);
}
