// Pinocchio side of the peer benchmark on a floating base (issue #16).
//
//   pinocchio_bench_base URDF INPUTS.txt RESULTS.json TIMINGS.json [MEASURE_MS]
//
// The URDF has no base joint: the model is built as Pinocchio builds a
// floating robot, `buildModel(urdf, JointModelFreeFlyer())` (root_joint at
// the identity), as kinodyn's `--base floating` / `Builder::base`.
//
// INPUTS.txt is written by `kinodyn-peer-bench export` (rust/src/lib.rs,
// `base_input_text`): "n_samples nq nv ee_link", the nv velocity names
// (the six of the base, `root_joint.vx` ... `root_joint.wz`, then the joints
// in kinodyn's order), then per sample one line each of q (nq: x, y, z, qx,
// qy, qz, qw, joints: Pinocchio's free-flyer layout), v, v̇, τ (nv: base
// linear and angular velocity in the base frame, then joint rates). The
// base's seven and six coordinates are Pinocchio's as they are; the joints
// are mapped by name (each must be a one-coordinate joint).
//
// RESULTS.json: Pinocchio's values on every sample, in kinodyn's v order
// (the names of INPUTS.txt): "tau" (rnea), "H" (crba's upper triangle,
// mirrored), "fd_qdd" (aba), "Ag" (computeCentroidalMap, 6 x nv row-major),
// "nle" (nonLinearEffects), "C" (computeCoriolisMatrix), "g"
// (computeGeneralizedGravity), for compare.py.
// TIMINGS.json: median ns per call of each timed function, cycling through the
// samples exactly as the Rust benches do ("-" writes the results only).
// PEER_BENCH_ONLY=name,name,... times only those functions (results: all).
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/centroidal.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace pin = pinocchio;
using Eigen::MatrixXd;
using Eigen::VectorXd;

static volatile double g_sink = 0.0;

struct Inputs
{
  size_t nq = 0, nv = 0;
  std::string ee;
  std::vector<std::string> names; // nv velocity names
  std::vector<std::vector<double>> q, v, a, tau;
};

static Inputs read_inputs(const std::string & path)
{
  std::ifstream in(path);
  if (!in)
  {
    std::cerr << "error: cannot read " << path << "\n";
    std::exit(2);
  }
  Inputs s;
  size_t count = 0;
  in >> count >> s.nq >> s.nv >> s.ee;
  s.names.resize(s.nv);
  for (auto & name : s.names)
    in >> name;
  auto row = [&](std::vector<std::vector<double>> & into, size_t len)
  {
    std::vector<double> x(len);
    for (auto & e : x)
    {
      std::string tok;
      in >> tok;
      e = std::strtod(tok.c_str(), nullptr);
    }
    into.push_back(x);
  };
  for (size_t i = 0; i < count; i++)
  {
    row(s.q, s.nq);
    row(s.v, s.nv);
    row(s.a, s.nv);
    row(s.tau, s.nv);
  }
  if (!in)
  {
    std::cerr << "error: " << path << " is truncated\n";
    std::exit(2);
  }
  return s;
}

static void put(std::ostream & o, const std::vector<double> & v)
{
  o << "[";
  for (size_t i = 0; i < v.size(); i++)
  {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v[i]);
    o << (i ? "," : "") << buf;
  }
  o << "]";
}

int main(int argc, char ** argv)
{
  if (argc < 5)
  {
    std::cerr << "usage: pinocchio_bench_base URDF INPUTS.txt RESULTS.json TIMINGS.json [MEASURE_MS]\n";
    return 2;
  }
  const double measure_ms = argc > 5 ? std::atof(argv[5]) : 1500.0;
  const Inputs s = read_inputs(argv[2]);
  const size_t nq = s.nq, nv = s.nv, count = s.q.size();

  pin::Model model;
  pin::urdf::buildModel(argv[1], pin::JointModelFreeFlyer(), model);
  pin::Data data(model);
  if ((size_t)model.nq != nq || (size_t)model.nv != nv || nq != nv + 1)
  {
    std::cerr << "error: Pinocchio nq, nv = " << model.nq << ", " << model.nv << "; kinodyn " << nq
              << ", " << nv << " (a free flyer expected)\n";
    return 2;
  }
  if (model.joints[1].shortname() != "JointModelFreeFlyer")
  {
    std::cerr << "error: Pinocchio's first joint is " << model.joints[1].shortname() << "\n";
    return 2;
  }
  // kinodyn v index i -> Pinocchio q and v index. The base's six (seven)
  // coordinates are in the same place; the joints are mapped by name.
  std::vector<int> idx_q(nv), idx_v(nv);
  for (size_t i = 0; i < 6; i++)
    idx_v[i] = (int)i;
  for (size_t i = 6; i < nv; i++)
  {
    const std::string & name = s.names[i];
    if (!model.existJointName(name))
    {
      std::cerr << "error: Pinocchio model has no joint " << name << "\n";
      return 2;
    }
    const pin::JointIndex j = model.getJointId(name);
    if (model.nqs[j] != 1 || model.nvs[j] != 1)
    {
      std::cerr << "error: joint " << name << " has nq " << model.nqs[j] << " in Pinocchio\n";
      return 2;
    }
    idx_q[i] = model.idx_qs[j];
    idx_v[i] = model.idx_vs[j];
  }
  {
    bool same = true;
    for (size_t i = 0; i < nv; i++)
      same &= idx_v[i] == (int)i;
    std::cerr << "  Pinocchio: free flyer + " << model.njoints - 2 << " joints, nq " << model.nq
              << ", nv " << model.nv << ", joint order "
              << (same ? "= kinodyn's" : "differs from kinodyn's (mapped by name)") << ":";
    for (pin::JointIndex j = 2; j < (pin::JointIndex)model.njoints; j++)
      std::cerr << " " << model.names[j];
    std::cerr << "\n";
  }

  // Inputs in Pinocchio's layout, built once (not timed).
  std::vector<VectorXd> Q, V, A, T;
  double worst_norm = 0.0;
  for (size_t k = 0; k < count; k++)
  {
    VectorXd q(model.nq), v(model.nv), a(model.nv), t(model.nv);
    for (int e = 0; e < 7; e++)
      q[e] = s.q[k][e];
    for (size_t i = 6; i < nv; i++)
      q[idx_q[i]] = s.q[k][i + 1];
    for (size_t i = 0; i < nv; i++)
    {
      v[idx_v[i]] = s.v[k][i];
      a[idx_v[i]] = s.a[k][i];
      t[idx_v[i]] = s.tau[k][i];
    }
    worst_norm = std::max(worst_norm, std::abs(q.segment<4>(3).norm() - 1.0));
    Q.push_back(q);
    V.push_back(v);
    A.push_back(a);
    T.push_back(t);
  }
  std::fprintf(stderr, "  inputs: worst | |quaternion| - 1 | = %.1e\n", worst_norm);

  // ---- results, kinodyn order ----
  {
    std::ofstream o(argv[3]);
    o << "{\"joint_names\":[";
    for (size_t i = 0; i < nv; i++)
      o << (i ? "," : "") << "\"" << s.names[i] << "\"";
    o << "],\"samples\":[";
    auto vec = [&](const VectorXd & x)
    {
      std::vector<double> out(nv);
      for (size_t i = 0; i < nv; i++)
        out[i] = x[idx_v[i]];
      return out;
    };
    auto mat = [&](const MatrixXd & m, bool upper_only)
    {
      std::vector<double> out(nv * nv);
      for (size_t i = 0; i < nv; i++)
        for (size_t j = 0; j < nv; j++)
        {
          int r = idx_v[i], c = idx_v[j];
          if (upper_only && r > c)
            std::swap(r, c);
          out[i * nv + j] = m(r, c);
        }
      return out;
    };
    for (size_t k = 0; k < count; k++)
    {
      o << (k ? "," : "") << "{";
      pin::rnea(model, data, Q[k], V[k], A[k]);
      o << "\"tau\":";
      put(o, vec(data.tau));
      pin::crba(model, data, Q[k]);
      o << ",\"H\":";
      put(o, mat(data.M, true));
      pin::aba(model, data, Q[k], V[k], T[k]);
      o << ",\"fd_qdd\":";
      put(o, vec(data.ddq));
      const auto & Ag = pin::computeCentroidalMap(model, data, Q[k]);
      std::vector<double> ag(6 * nv);
      for (int r = 0; r < 6; r++)
        for (size_t i = 0; i < nv; i++)
          ag[r * nv + i] = Ag(r, idx_v[i]);
      o << ",\"Ag\":";
      put(o, ag);
      pin::nonLinearEffects(model, data, Q[k], V[k]);
      o << ",\"nle\":";
      put(o, vec(data.nle));
      pin::computeCoriolisMatrix(model, data, Q[k], V[k]);
      o << ",\"C\":";
      put(o, mat(data.C, false));
      pin::computeGeneralizedGravity(model, data, Q[k]);
      o << ",\"g\":";
      put(o, vec(data.g));
      o << "}";
    }
    o << "]}\n";
  }

  // ---- timings ("-" for TIMINGS.json: results only) ----
  if (std::string(argv[4]) == "-")
    return 0;
  using Clock = std::chrono::steady_clock;
  struct Timed
  {
    const char * name;
    const char * what;
    std::function<double(size_t)> f;
  };
  // Each lambda does exactly the work of one call and returns one number of
  // the result (accumulated into a volatile sink so nothing is optimised away).
  std::vector<Timed> fns = {
    {"inverse_dynamics", "rnea",
     [&](size_t k) { return pin::rnea(model, data, Q[k], V[k], A[k])[0]; }},
    {"mass_matrix", "crba (upper triangle)",
     [&](size_t k) { return pin::crba(model, data, Q[k])(0, 0); }},
    {"forward_dynamics", "aba",
     [&](size_t k) { return pin::aba(model, data, Q[k], V[k], T[k])[0]; }},
    {"centroidal_map", "computeCentroidalMap",
     [&](size_t k) { return pin::computeCentroidalMap(model, data, Q[k])(0, 0); }},
    {"nonlinear_effects", "nonLinearEffects",
     [&](size_t k) { return pin::nonLinearEffects(model, data, Q[k], V[k])[0]; }},
    {"coriolis", "computeCoriolisMatrix",
     [&](size_t k) { return pin::computeCoriolisMatrix(model, data, Q[k], V[k])(0, 0); }},
    {"gravity", "computeGeneralizedGravity",
     [&](size_t k) { return pin::computeGeneralizedGravity(model, data, Q[k])[0]; }},
  };
  // PEER_BENCH_ONLY: a comma-separated list of the functions to time.
  if (const char * only = std::getenv("PEER_BENCH_ONLY"); only && *only)
  {
    const std::string list = std::string(",") + only + ",";
    fns.erase(std::remove_if(fns.begin(), fns.end(),
                             [&](const Timed & t)
                             { return list.find(std::string(",") + t.name + ",") == std::string::npos; }),
              fns.end());
  }

  std::ofstream o(argv[4]);
  o << "{";
  bool first = true;
  for (auto & t : fns)
  {
    // As bench.cpp: batches of about 2 ms, 300 ms warm-up, batches for
    // measure_ms, the median of the batches' per-call means.
    size_t k = 0;
    auto run = [&](size_t calls)
    {
      double acc = 0.0;
      for (size_t c = 0; c < calls; c++)
      {
        k = (k + 1) % count;
        acc += t.f(k);
      }
      g_sink = g_sink + acc;
    };
    size_t batch = 16;
    for (;;)
    {
      auto t0 = Clock::now();
      run(batch);
      double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      if (ms > 2.0)
        break;
      batch *= 2;
    }
    auto warm_end = Clock::now() + std::chrono::milliseconds(300);
    while (Clock::now() < warm_end)
      run(batch);
    std::vector<double> per_call;
    auto end = Clock::now() + std::chrono::microseconds((long)(measure_ms * 1000));
    while (Clock::now() < end || per_call.size() < 20)
    {
      auto t0 = Clock::now();
      run(batch);
      double ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
      per_call.push_back(ns / batch);
    }
    std::sort(per_call.begin(), per_call.end());
    double median = per_call[per_call.size() / 2];
    o << (first ? "" : ",") << "\"" << t.name << "\":{\"median_ns\":" << median
      << ",\"min_ns\":" << per_call.front() << ",\"batches\":" << per_call.size()
      << ",\"calls_per_batch\":" << batch << ",\"what\":\"" << t.what << "\"}";
    first = false;
    std::fprintf(stderr, "  %-28s %10.1f ns  (%s)\n", t.name, median, t.what);
  }
  o << "}\n";
  return 0;
}
