// Temporary output files removed when a fatal signal (SIGINT, SIGTERM, SIGHUP, and
// SIGPIPE: `-o - | head` with a file output beside it) ends the command, which then exits
// with status 128 + the signal's number, as a shell reports it.
//
// The handler may only make async-signal-safe calls, so the paths live in a fixed table
// of plain character arrays filled before the file is created, and the handler does
// nothing but unlink() each one in use and _exit(). SIGKILL cannot be caught: it can leave
// a temporary behind (README.md, "Exit status", says how they are named).
#pragma once

namespace eulerlab::cli {

// Installs the handlers; a signal the parent set to be ignored stays ignored.
void install_temp_cleanup();

// Enters path into the table; returns its slot, or -1 when the path is too long or the
// table is full (the caller refuses the output then).
int register_temp(const char* path);

// Removes the slot's entry (after the file was renamed into place or removed).
void unregister_temp(int slot);

}  // namespace eulerlab::cli
