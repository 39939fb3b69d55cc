// The host link on a Unix-domain datagram socket (hal/linux/unix_port.h): datagrams both
// ways with their boundaries, strangers dropped, a file that is not a socket left alone, a
// stale socket replaced, and the socket file removed on close.
#include "hal/linux/unix_port.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

namespace tactus::hal {
namespace {

std::string Path(const std::string& name) {
  return "/tmp/tactus-unix-test-" + std::to_string(::getpid()) + "-" + name;
}

bool Exists(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0;
}

Status ReceiveSoon(UnixPort& port, std::uint8_t* data, std::size_t capacity, std::size_t& n) {
  for (int i = 0; i < 200; ++i) {
    if (port.Receive(data, capacity, n) == Status::kOk) return Status::kOk;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return Status::kBusy;
}

TEST(UnixPort, CarriesDatagramsBothWaysAndDropsStrangers) {
  const std::string fw = Path("fw"), host = Path("host"), other = Path("other");
  UnixPort a, b, stranger;
  ASSERT_EQ(a.Open({fw, host}), "");
  ASSERT_EQ(b.Open({host, fw}), "");
  ASSERT_EQ(stranger.Open({other, fw}), "");
  const std::uint8_t one[3] = {1, 2, 3}, two[5] = {9, 8, 7, 6, 5};
  ASSERT_EQ(b.Send(one, 3), Status::kOk);
  ASSERT_EQ(b.Send(two, 5), Status::kOk);
  ASSERT_EQ(stranger.Send(one, 3), Status::kOk);
  std::array<std::uint8_t, 16> buf{};
  std::size_t n = 0;
  ASSERT_EQ(ReceiveSoon(a, buf.data(), buf.size(), n), Status::kOk);
  EXPECT_EQ(n, 3u);
  ASSERT_EQ(ReceiveSoon(a, buf.data(), buf.size(), n), Status::kOk);
  EXPECT_EQ(n, 5u);  // its own datagram, not run into the first
  EXPECT_EQ(buf[4], 5);
  EXPECT_EQ(a.Receive(buf.data(), buf.size(), n), Status::kBusy);
  EXPECT_EQ(a.Counters().rejected, 1u);  // the stranger's
  ASSERT_EQ(a.Send(two, 5), Status::kOk);
  ASSERT_EQ(ReceiveSoon(b, buf.data(), buf.size(), n), Status::kOk);
  EXPECT_EQ(n, 5u);
  std::array<std::uint8_t, 2> small{};
  ASSERT_EQ(a.Send(two, 5), Status::kOk);
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(b.Receive(small.data(), small.size(), n), Status::kBusy);
  EXPECT_EQ(b.Counters().truncated, 1u);
  a.Close();
  EXPECT_FALSE(Exists(fw));                  // the file goes with the socket
  EXPECT_EQ(b.Send(one, 3), Status::kBusy);  // nobody bound there now: dropped, counted
  EXPECT_EQ(b.Counters().send_busy, 1u);
}

TEST(UnixPort, LeavesAFileAloneAndReplacesAStaleSocket) {
  const std::string file = Path("file"), peer = Path("peer"), stale = Path("stale");
  std::ofstream(file) << "not a socket";
  UnixPort p;
  EXPECT_EQ(p.Open({file, peer}), "'" + file + "' exists and is not a socket: not replaced");
  EXPECT_TRUE(Exists(file));
  std::remove(file.c_str());
  // A crashed run's socket file: bound, then closed without removing it.
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::snprintf(addr.sun_path, sizeof addr.sun_path, "%s", stale.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
  ::close(fd);
  ASSERT_TRUE(Exists(stale));
  EXPECT_EQ(p.Open({stale, peer}), "");
  EXPECT_NE(p.Open({std::string(200, 'x'), peer}).find("a Unix socket path is 1 to 107"),
            std::string::npos);
}

}  // namespace
}  // namespace tactus::hal
