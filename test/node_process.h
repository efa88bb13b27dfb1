// A ROS node's operating-system process, for tests that must know whether the process
// itself is alive (the fuzzer, the fault tests): the master keeps a dead node registered,
// so registration proves nothing. The pid comes from the node's own XML-RPC getPid, at the
// URI the master gives.
#pragma once

#include <fstream>
#include <string>

#include <ros/master.h>
#include <ros/network.h>
#include <ros/this_node.h>
#include <xmlrpcpp/XmlRpc.h>

namespace wildos_test {

// The pid of the node `name` (e.g. "/wildos_manager"), or -1 when the master does not
// know it or the node does not answer.
inline int nodePid(const std::string& name) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = name;
  if (!ros::master::execute("lookupNode", args, result, payload, false)) return -1;
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port)) return -1;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue pid_args, pid_result;
  pid_args[0] = ros::this_node::getName();
  if (!client.execute("getPid", pid_args, pid_result) || pid_result.getType() != XmlRpc::XmlRpcValue::TypeArray ||
      pid_result.size() < 3 || static_cast<int>(pid_result[0]) != 1)
    return -1;
  return static_cast<int>(pid_result[2]);
}

// True when process `pid` exists and is not a zombie (state Z: dead, not yet reaped by
// roslaunch) or dead (X): read from /proc/PID/stat, whose state follows the parenthesised
// command name.
inline bool processAlive(int pid) {
  if (pid <= 0) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const size_t close = line.rfind(')');
  if (close == std::string::npos || close + 2 >= line.size()) return false;
  const char state = line[close + 2];
  return state != 'Z' && state != 'X' && state != 'x';
}

// A field of /proc/PID/status ("CapEff", "SigIgn"), empty when there is none.
inline std::string processStatus(int pid, const std::string& field) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(field + ":", 0) == 0) return line.substr(field.size() + 1);
  return "";
}

}  // namespace wildos_test
