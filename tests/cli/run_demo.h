// run_demo.h: runs dlls-demo as a child process and captures its exit status and output.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

struct DemoResult {
    int status = -1;
    std::string out, err;
};

inline std::string shellQuote(const std::string &s) {
    std::string quoted = "'";
    for (char c : s) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

inline std::string readFile(const std::filesystem::path &path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// stdinFile: what the program reads on standard input (default: nothing).
// Runs the program at `exe` (a dlls-demo) with args.
inline DemoResult runDemoAt(const std::string &exe, const std::vector<std::string> &args,
                            const std::string &stdinFile = "/dev/null") {
    static int counter = 0;
    const auto dir = std::filesystem::temp_directory_path() /
                     ("dlls-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(dir);
    std::string command = shellQuote(exe);
    for (const auto &a : args) command.append(" ").append(shellQuote(a));
    command += " >" + shellQuote((dir / "out").string()) + " 2>" +
               shellQuote((dir / "err").string()) + " <" + shellQuote(stdinFile);
    const int raw = std::system(command.c_str());
    DemoResult result;
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    result.out = readFile(dir / "out");
    result.err = readFile(dir / "err");
    std::filesystem::remove_all(dir);
    return result;
}

inline DemoResult runDemo(const std::vector<std::string> &args,
                          const std::string &stdinFile = "/dev/null") {
    return runDemoAt(DLLS_DEMO_PATH, args, stdinFile);
}
