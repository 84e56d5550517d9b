// Pinocchio side of the scaling table (issue #13, tools/peer-bench/scaling.sh).
//
//   pinocchio_scaling URDF INPUTS.txt RESULTS.json TIMINGS.json|- [MEASURE_MS]
//
// URDF and INPUTS.txt are written by `kinodyn-scaling export` (see
// scaling/src/main.rs): "n_samples n_joints ee_link", the joint names
// (kinodyn order = URDF document order), then per sample one line each of
// q, qd, qdd, tau. Joints are mapped by name (on a tree Pinocchio's order is
// depth-first, not the document's). The synthetic robots have revolute
// joints only: a joint with nq != 1, a joint count other than the DoF count,
// or a missing frame is refused.
//
// RESULTS.json: Pinocchio's values on every sample in compare.py's format
// (kinodyn joint order): ee_pos, ee_rot (oMf of the frame, row-major), the
// jacobian (computeFrameJacobian LOCAL_WORLD_ALIGNED, 6 x n row-major, rows
// [linear; angular]), H (crba's upper triangle mirrored), tau (rnea), fd_qdd
// (aba). The WORLD-convention crba and aba are checked against the default
// (LOCAL) ones on every sample (1e-9) and timed as extra rows.
// TIMINGS.json: median ns per call of each timed function, cycling through the
// samples as the Rust side does ("-": results only).
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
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
#include <map>
#include <string>
#include <vector>

namespace pin = pinocchio;
using Eigen::MatrixXd;
using Eigen::VectorXd;

static volatile double g_sink = 0.0;

struct Inputs
{
  std::string ee;
  std::vector<std::string> names;
  std::vector<std::vector<double>> q, qd, qdd, tau;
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
  size_t count = 0, n = 0;
  in >> count >> n >> s.ee;
  s.names.resize(n);
  for (auto & name : s.names)
    in >> name;
  auto row = [&](std::vector<std::vector<double>> & into)
  {
    std::vector<double> v(n);
    for (auto & x : v)
    {
      std::string tok;
      in >> tok;
      x = std::strtod(tok.c_str(), nullptr);
    }
    into.push_back(v);
  };
  for (size_t i = 0; i < count; i++)
  {
    row(s.q);
    row(s.qd);
    row(s.qdd);
    row(s.tau);
  }
  if (!in || count == 0 || n == 0)
  {
    std::cerr << "error: " << path << " is truncated or empty\n";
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

// Worst |a - b| / max(1, |b|) over two vectors or matrices of one shape.
static double worst(const MatrixXd & a, const MatrixXd & b)
{
  double w = 0.0;
  for (Eigen::Index i = 0; i < a.size(); i++)
    w = std::max(w, std::abs(a.data()[i] - b.data()[i]) / std::max(1.0, std::abs(b.data()[i])));
  return w;
}

int main(int argc, char ** argv)
{
  if (argc < 5)
  {
    std::cerr << "usage: pinocchio_scaling URDF INPUTS.txt RESULTS.json TIMINGS.json|- [MEASURE_MS]\n";
    return 2;
  }
  const double measure_ms = argc > 5 ? std::atof(argv[5]) : 1000.0;
  const Inputs s = read_inputs(argv[2]);
  const size_t n = s.names.size(), count = s.q.size();

  pin::Model model;
  pin::urdf::buildModel(argv[1], model);
  pin::Data data(model);
  if (!model.existFrame(s.ee))
  {
    std::cerr << "error: Pinocchio model has no frame " << s.ee << "\n";
    return 2;
  }
  const pin::FrameIndex frame = model.getFrameId(s.ee);
  if ((size_t)model.nv != n || (size_t)model.nq != n || (size_t)model.njoints - 1 != n)
  {
    std::cerr << "error: Pinocchio nq = " << model.nq << ", nv = " << model.nv << ", "
              << model.njoints - 1 << " joints; kinodyn has " << n << " DoFs\n";
    return 2;
  }
  std::vector<int> idx_v; // kinodyn joint i -> Pinocchio velocity index
  for (const auto & name : s.names)
  {
    if (!model.existJointName(name))
    {
      std::cerr << "error: Pinocchio model has no joint " << name << "\n";
      return 2;
    }
    const pin::JointIndex j = model.getJointId(name);
    if (model.nqs[j] != 1 || model.nvs[j] != 1)
    {
      std::cerr << "error: joint " << name << " has nq = " << model.nqs[j]
                << " in Pinocchio (revolute joints only here)\n";
      return 2;
    }
    idx_v.push_back(model.idx_vs[j]);
  }
  {
    bool same = true;
    for (size_t i = 0; i < n; i++)
      same &= idx_v[i] == (int)i;
    std::map<std::string, int> kinds;
    for (pin::JointIndex j = 1; j < (pin::JointIndex)model.njoints; j++)
      kinds[model.joints[j].shortname()]++;
    std::cerr << "  Pinocchio: " << model.njoints - 1 << " joints, order "
              << (same ? "= kinodyn's" : "differs from kinodyn's (mapped by name)") << "; joint types:";
    for (const auto & [k, c] : kinds)
      std::cerr << " " << k << " " << c;
    std::cerr << "\n";
  }

  // Inputs in Pinocchio's layout, built once (not timed).
  std::vector<VectorXd> Q, V, A, T;
  for (size_t k = 0; k < count; k++)
  {
    VectorXd q(model.nq), v(model.nv), a(model.nv), t(model.nv);
    for (size_t i = 0; i < n; i++)
    {
      q[idx_v[i]] = s.q[k][i];
      v[idx_v[i]] = s.qd[k][i];
      a[idx_v[i]] = s.qdd[k][i];
      t[idx_v[i]] = s.tau[k][i];
    }
    Q.push_back(q);
    V.push_back(v);
    A.push_back(a);
    T.push_back(t);
  }
  pin::Data::Matrix6x J = pin::Data::Matrix6x::Zero(6, model.nv);

  // ---- results, kinodyn order ----
  {
    std::ofstream o(argv[3]);
    o << "{\"joint_names\":[";
    for (size_t i = 0; i < n; i++)
      o << (i ? "," : "") << "\"" << s.names[i] << "\"";
    o << "],\"samples\":[";
    auto vec = [&](const VectorXd & x)
    {
      std::vector<double> out(n);
      for (size_t i = 0; i < n; i++)
        out[i] = x[idx_v[i]];
      return out;
    };
    double world_crba = 0.0, world_aba = 0.0;
    for (size_t k = 0; k < count; k++)
    {
      o << (k ? "," : "") << "{";
      J.setZero();
      pin::computeFrameJacobian(model, data, Q[k], frame, pin::LOCAL_WORLD_ALIGNED, J);
      const pin::SE3 & x = data.oMf[frame];
      std::vector<double> pos(x.translation().data(), x.translation().data() + 3), rot(9);
      for (int e = 0; e < 9; e++)
        rot[e] = x.rotation()(e / 3, e % 3);
      o << "\"ee_pos\":";
      put(o, pos);
      o << ",\"ee_rot\":";
      put(o, rot);
      std::vector<double> jac(6 * n);
      for (int r = 0; r < 6; r++)
        for (size_t i = 0; i < n; i++)
          jac[r * n + i] = J(r, idx_v[i]);
      o << ",\"jacobian\":";
      put(o, jac);

      data.M.setZero();
      pin::crba(model, data, Q[k]);
      std::vector<double> h(n * n);
      for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++)
        {
          int a = idx_v[i], b = idx_v[j];
          if (a > b)
            std::swap(a, b); // crba fills the upper triangle
          h[i * n + j] = data.M(a, b);
        }
      o << ",\"H\":";
      put(o, h);
      const MatrixXd M_local = data.M.triangularView<Eigen::Upper>();
      data.M.setZero();
      pin::crba(model, data, Q[k], pin::Convention::WORLD);
      world_crba = std::max(world_crba, worst(MatrixXd(data.M.triangularView<Eigen::Upper>()), M_local));

      pin::rnea(model, data, Q[k], V[k], A[k]);
      o << ",\"tau\":";
      put(o, vec(data.tau));
      pin::aba(model, data, Q[k], V[k], T[k]);
      const VectorXd ddq_local = data.ddq;
      o << ",\"fd_qdd\":";
      put(o, vec(ddq_local));
      pin::aba(model, data, Q[k], V[k], T[k], pin::Convention::WORLD);
      world_aba = std::max(world_aba, worst(data.ddq, ddq_local));
      o << "}";
    }
    o << "]}\n";
    std::fprintf(stderr, "  Pinocchio: WORLD vs LOCAL convention, worst over the samples: crba %.1e, aba %.1e\n",
                 world_crba, world_aba);
    if (!(world_crba <= 1e-9) || !(world_aba <= 1e-9))
    {
      std::cerr << "error: Pinocchio's WORLD and LOCAL conventions disagree beyond 1e-9\n";
      return 1;
    }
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
    {"fk_jacobian", "computeFrameJacobian(LOCAL_WORLD_ALIGNED) (it also leaves oMf[frame])",
     [&](size_t k)
     {
       pin::computeFrameJacobian(model, data, Q[k], frame, pin::LOCAL_WORLD_ALIGNED, J);
       return J(0, 0) + data.oMf[frame].translation()[0];
     }},
    {"inverse_dynamics", "rnea",
     [&](size_t k) { return pin::rnea(model, data, Q[k], V[k], A[k])[0]; }},
    {"mass_matrix", "crba (upper triangle, default LOCAL convention)",
     [&](size_t k) { return pin::crba(model, data, Q[k])(0, 0); }},
    {"forward_dynamics", "aba (default LOCAL convention)",
     [&](size_t k) { return pin::aba(model, data, Q[k], V[k], T[k])[0]; }},
    {"mass_matrix_world", "crba(Convention::WORLD) (upper triangle)",
     [&](size_t k) { return pin::crba(model, data, Q[k], pin::Convention::WORLD)(0, 0); }},
    {"forward_dynamics_world", "aba(Convention::WORLD)",
     [&](size_t k) { return pin::aba(model, data, Q[k], V[k], T[k], pin::Convention::WORLD)[0]; }},
  };

  std::ofstream o(argv[4]);
  o << "{";
  bool first = true;
  for (auto & t : fns)
  {
    // Batch size: about 2 ms per batch; warm up 300 ms; then batches for
    // measure_ms (at least 20); the median of the per-call means of the batches.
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
    std::fprintf(stderr, "  %-24s %12.1f ns  (%s)\n", t.name, median, t.what);
  }
  o << "}\n";
  return 0;
}
