// cli_fuzz CHAPTER SHADER_DIR WORK_DIR CASES SEED: runs a chapter CASES times as a real process
// with generated argument lists (tests/cli_fuzz_cases.hpp: seeded, so a failure repeats), each
// headless, at most 64x64 and a few frames. Every run must exit 0, 1 or 2 within its time; on 1
// or 2 with exactly one line on stderr that starts with the program's name; on 0 with nothing
// on stderr; and never with a sanitizer's report. Prints each failing case (its arguments, its
// status and its stderr) and a summary; exit 0 when every case holds, 1 when not, 2 on bad usage.
#include "cli_fuzz_cases.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Run {
    int status = -1;  // the exit status; -1 if killed by a signal or by the timeout
    std::string signal;
    std::string out;
    std::string err;
};

std::string readAll(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// Runs `exe args...` with stdout and stderr in files of `work`, killed after `timeout`.
Run runProcess(const std::string& exe, const std::vector<std::string>& args, const fs::path& work,
               std::chrono::seconds timeout) {
    const fs::path outPath = work / "stdout.txt";
    const fs::path errPath = work / "stderr.txt";
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (const std::string& arg : args) {
        argv.push_back(const_cast<char*>(arg.c_str()));
    }
    argv.push_back(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        const int out = open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(out, 1);
        dup2(err, 2);
        execv(exe.c_str(), argv.data());
        _exit(127);
    }
    Run run;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            run.signal = "timeout";
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (run.signal.empty() && WIFEXITED(status)) {
        run.status = WEXITSTATUS(status);
    } else if (run.signal.empty()) {
        run.signal = "signal " + std::to_string(WTERMSIG(status));
    }
    run.out = readAll(outPath);
    run.err = readAll(errPath);
    return run;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        out.push_back(line);
    }
    return out;
}

// What is wrong with a run, or empty.
std::string fault(const Run& run, const std::string& program) {
    if (!run.signal.empty()) {
        return "ended by " + run.signal;
    }
    if (run.err.find("Sanitizer") != std::string::npos ||
        run.err.find("runtime error:") != std::string::npos) {
        return "a sanitizer's report";
    }
    if (run.status != 0 && run.status != 1 && run.status != 2) {
        return "exit status " + std::to_string(run.status);
    }
    const std::vector<std::string> errLines = lines(run.err);
    if (run.status == 0) {
        return run.err.empty() ? "" : "exit 0 with output on stderr";
    }
    if (errLines.size() != 1 || run.err.back() != '\n') {
        return "exit " + std::to_string(run.status) + " with " + std::to_string(errLines.size()) +
               " lines on stderr (one expected)";
    }
    if (errLines[0].rfind(program + ": ", 0) != 0) {
        return "a message that does not start with the program's name";
    }
    return "";
}

// The case as a shell would take it, control characters escaped, huge arguments cut.
std::string shown(const std::vector<std::string>& args) {
    std::string text;
    for (const std::string& arg : args) {
        text += " '";
        for (std::size_t i = 0; i < arg.size() && i < 80; ++i) {
            const auto c = static_cast<unsigned char>(arg[i]);
            if (c < 0x20 || c == 0x7f || c == '\'') {
                char escaped[8];
                std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
                text += escaped;
            } else {
                text += static_cast<char>(c);
            }
        }
        text += arg.size() > 80 ? "...(" + std::to_string(arg.size()) + " bytes)'" : "'";
    }
    return text;
}

// The chapter's parameter names (--list-params) and views (--help).
void describeChapter(const std::string& exe, const fs::path& work, std::vector<std::string>& params,
                     std::vector<std::string>& views) {
    const Run list =
        runProcess(exe, {"--headless", "--list-params"}, work, std::chrono::seconds(30));
    for (const std::string& line : lines(list.out)) {
        const std::string name = line.substr(0, line.find(' '));
        if (!name.empty() && name != "name") {
            params.push_back(name);
        }
    }
    const Run help = runProcess(exe, {"--headless", "--help"}, work, std::chrono::seconds(30));
    for (const std::string& line : lines(help.out)) {
        if (line.rfind("views:", 0) == 0) {
            std::stringstream words(line.substr(6));
            std::string view;
            while (words >> view) {
                views.push_back(view);
            }
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 6) {
        std::cerr << "usage: cli_fuzz CHAPTER SHADER_DIR WORK_DIR CASES SEED\n";
        return 2;
    }
    const std::string exe = argv[1];
    const fs::path work = argv[3];
    const int cases = std::atoi(argv[4]);
    const auto seed = static_cast<std::uint32_t>(std::strtoul(argv[5], nullptr, 10));
    fs::create_directories(work);
    std::vector<std::string> params;
    std::vector<std::string> views;
    describeChapter(exe, work, params, views);
    if (params.empty() || views.empty()) {
        std::cerr << "cli_fuzz: " << exe << " lists no parameters or no views\n";
        return 1;
    }
    const std::string program = fs::path(exe).filename().string();
    water::fuzz::ArgGenerator generator(seed, params, views,
                                        water::fuzz::Limits{true, work.string(), argv[2]});
    std::map<int, int> statuses;
    int failures = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < cases; ++i) {
        const std::vector<std::string> args = generator.next();
        const Run run = runProcess(exe, args, work, std::chrono::seconds(60));
        ++statuses[run.status];
        const std::string what = fault(run, program);
        if (!what.empty()) {
            ++failures;
            std::cout << "FAIL case " << i << " (" << what << "):" << shown(args) << "\n"
                      << "  exit " << run.status << " " << run.signal << "; stderr:\n"
                      << run.err.substr(0, 2000) << "\n";
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "cli_fuzz: " << cases << " runs of " << program << " (seed " << seed << ") in "
              << seconds << " s:";
    for (const auto& [status, count] : statuses) {
        std::cout << " exit " << status << ": " << count << ";";
    }
    std::cout << " " << failures << " failed\n";
    return failures == 0 ? 0 : 1;
}
