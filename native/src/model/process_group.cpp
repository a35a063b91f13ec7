// c10d process group over Gloo (process_group.h).
#define USE_C10D_GLOO 1
#include "process_group.h"

#include <chrono>
#include <cstdlib>
#include <sstream>

#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include "sinc/error.h"
#include "sinc/log.h"

namespace sinc {
namespace detail {

struct ProcessGroup::Impl {
  c10::intrusive_ptr<c10d::TCPStore> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
};

namespace {
std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

bool loopback(const std::string& addr) { return addr == "localhost" || addr.rfind("127.", 0) == 0; }

// Gloo's network device: the interface GLOO_SOCKET_IFNAME names (as PyTorch reads it), loopback
// when the job meets on loopback, else the one this host's name resolves to.
std::shared_ptr<gloo::transport::Device> gloo_device(const std::string& master_addr) {
  if (const char* ifname = std::getenv("GLOO_SOCKET_IFNAME"))
    return c10d::ProcessGroupGloo::createDeviceForInterface(ifname);
  if (loopback(master_addr)) return c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1");
  return c10d::ProcessGroupGloo::createDefaultDevice();
}
}  // namespace

uint64_t text_hash(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

uint64_t clips_fingerprint(const std::vector<const Clip*>& clips) {
  std::string text;
  for (const Clip* c : clips) text += c->id + ":" + std::to_string(c->motion.frames()) + ";";
  return text_hash(text);
}

uint64_t weights_fingerprint(const std::vector<torch::Tensor>& tensors) {
  std::ostringstream sums;
  sums.precision(17);
  for (const auto& t : tensors) sums << t.detach().to(torch::kDouble).sum().item<double>() << " ";
  return text_hash(sums.str());
}

ProcessGroup::ProcessGroup(const ParallelParams& params, std::string who)
    : params_(params), who_(std::move(who)), impl_(std::make_unique<Impl>()) {
  parallel_params_validate(params_);
  const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(params_.timeout_s * 1000));
  const std::string where = params_.master_addr + ":" + std::to_string(params_.master_port);
  const std::string me = "rank " + std::to_string(params_.rank) + " of " + std::to_string(params_.world_size);
  try {
    c10d::TCPStoreOptions options;
    options.port = static_cast<uint16_t>(params_.master_port);
    options.isServer = params_.rank == 0;
    options.numWorkers = params_.world_size;
    options.waitWorkers = true;
    options.timeout = timeout;
    impl_->store = c10::make_intrusive<c10d::TCPStore>(params_.master_addr, options);
  } catch (const std::exception& e) {
    throw Error(who_ + ": " + me + ": the ranks did not meet at " + where + " within " +
                std::to_string(static_cast<int>(params_.timeout_s)) + " s (" +
                (params_.rank == 0 ? "rank 0 serves the rendezvous there: is the port free, and are all ranks started?"
                                   : "rank 0 serves the rendezvous: is it running, and is MASTER_ADDR:MASTER_PORT the same "
                                     "on every rank?") +
                "): " + first_line(e.what()));
  }
  try {
    auto options = c10d::ProcessGroupGloo::Options::create(timeout);
    options->devices.push_back(gloo_device(params_.master_addr));
    impl_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(impl_->store, params_.rank, params_.world_size, options);
  } catch (const std::exception& e) {
    throw Error(who_ + ": " + me + ": the process group over " + where + " could not connect: " + first_line(e.what()));
  }
  log_message(SINC_LOG_INFO, who_ + ": " + me + " joined the process group at " + where + " (Gloo)");
}

ProcessGroup::~ProcessGroup() = default;

void ProcessGroup::fail(const std::string& what, const std::exception& e) const {
  throw Error(who_ + ": rank " + std::to_string(params_.rank) + " of " + std::to_string(params_.world_size) + ": " +
              what + " failed: another rank stopped (it exited, or gave no answer within " +
              std::to_string(static_cast<int>(params_.timeout_s)) + " s): " + first_line(e.what()));
}

namespace {
void all_reduce(c10d::ProcessGroupGloo& group, torch::Tensor& t, c10d::ReduceOp::RedOpType op) {
  std::vector<at::Tensor> tensors{t};
  c10d::AllreduceOptions options;
  options.reduceOp = op;
  group.allreduce(tensors, options)->wait();
}
}  // namespace

void ProcessGroup::sum_in_place(torch::Tensor& t) const {
  try {
    all_reduce(*impl_->group, t, c10d::ReduceOp::SUM);
  } catch (const std::exception& e) {
    fail("an all-reduce", e);
  }
}

void ProcessGroup::max_in_place(torch::Tensor& t) const {
  try {
    all_reduce(*impl_->group, t, c10d::ReduceOp::MAX);
  } catch (const std::exception& e) {
    fail("an all-reduce", e);
  }
}

torch::Tensor ProcessGroup::sum(const torch::Tensor& local) const {
  auto t = local.detach().to(torch::kCPU).contiguous().clone();
  sum_in_place(t);
  return t.to(local.device());
}

void ProcessGroup::check_same(const std::string& what, uint64_t value) const {
  // The hash's high 63 bits, as MIN and MAX over the ranks: equal only when every rank agrees.
  const int64_t v = static_cast<int64_t>(value >> 1);
  auto lo = torch::full({1}, -v, torch::kLong), hi = torch::full({1}, v, torch::kLong);  // -max(-v) = min(v)
  max_in_place(lo);
  max_in_place(hi);
  if (-lo[0].item<int64_t>() != hi[0].item<int64_t>())
    throw Error(who_ + ": rank " + std::to_string(params_.rank) + " of " + std::to_string(params_.world_size) +
                ": the ranks were started with different " + what + " (every rank needs the same)");
}

void ProcessGroup::broadcast_from_rank0(const std::vector<torch::Tensor>& tensors) const {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> parts;
  for (const auto& t : tensors) parts.push_back(t.detach().reshape({-1}).to(torch::kCPU, torch::kFloat32));
  std::vector<at::Tensor> flat{torch::cat(parts)};
  try {
    c10d::BroadcastOptions options;
    options.rootRank = 0;
    impl_->group->broadcast(flat, options)->wait();
  } catch (const std::exception& e) {
    fail("sharing rank 0's starting weights", e);
  }
  int64_t offset = 0;
  for (const auto& t : tensors) {
    t.detach().copy_(flat[0].narrow(0, offset, t.numel()).view_as(t));
    offset += t.numel();
  }
}

void ProcessGroup::average_gradients(const std::vector<torch::Tensor>& params, torch::Tensor& extra) const {
  std::vector<torch::Tensor> parts;
  for (const auto& p : params)
    if (p.grad().defined()) parts.push_back(p.grad().reshape({-1}).to(torch::kCPU, torch::kFloat32));
  parts.push_back(extra.to(torch::kCPU, torch::kFloat32));
  auto flat = torch::cat(parts);
  sum_in_place(flat);
  flat.div_(static_cast<double>(params_.world_size));
  int64_t offset = 0;
  for (const auto& p : params) {
    if (!p.grad().defined()) continue;
    auto g = p.grad();
    g.copy_(flat.narrow(0, offset, g.numel()).view_as(g));
    offset += g.numel();
  }
  extra = flat.narrow(0, offset, extra.numel()).clone();
}

}  // namespace detail
}  // namespace sinc
