// Pinocchio side of the peer benchmark.
//
//   pinocchio_bench URDF INPUTS.txt RESULTS.json TIMINGS.json [MEASURE_MS]
//
// INPUTS.txt is written by `kinodyn-peer-bench export` (see rust/src/lib.rs):
// "n_samples n_joints ee_link", the joint names (kinodyn order), then per
// sample one line each of q, qd, qdd, tau. Joints are mapped by name, so any
// joint order works; a continuous joint (nq = 2 in Pinocchio) gets (cos, sin).
//
// RESULTS.json: Pinocchio's values on every sample, in `kinodyn eval` output
// format (kinodyn joint order; H symmetrised from crba's upper triangle, H^-1
// from computeMinverse's and computeABADerivatives' upper triangles) plus
// "nle", "Minv" and "Y" (computeJointTorqueRegressor: rows in kinodyn joint
// order, ten columns per body, the bodies' blocks in kinodyn joint order, each
// mapped by joint name from Pinocchio's joint order), for compare.py.
// TIMINGS.json: median ns per call of each timed function, cycling through the
// samples exactly as the Rust benches do ("-" writes the results only).
// PEER_BENCH_ONLY=name,name,... times only those functions (results: all).
#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/regressor.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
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
#include <sstream>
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
  if (!in)
  {
    std::cerr << "error: " << path << " is truncated\n";
    std::exit(2);
  }
  return s;
}

// kinodyn joint i <-> Pinocchio indices.
struct Map
{
  std::vector<int> idx_q, idx_v, nq;
  std::vector<int> joint; // Pinocchio JointIndex (regressor block joint - 1)
};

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
    std::cerr << "usage: pinocchio_bench URDF INPUTS.txt RESULTS.json TIMINGS.json [MEASURE_MS]\n";
    return 2;
  }
  const double measure_ms = argc > 5 ? std::atof(argv[5]) : 1500.0;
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
  if ((size_t)model.nv != n)
  {
    std::cerr << "error: Pinocchio nv = " << model.nv << ", kinodyn has " << n << " DoFs\n";
    return 2;
  }
  Map map;
  for (const auto & name : s.names)
  {
    if (!model.existJointName(name))
    {
      std::cerr << "error: Pinocchio model has no joint " << name << "\n";
      return 2;
    }
    const pin::JointIndex j = model.getJointId(name);
    map.idx_q.push_back(model.idx_qs[j]);
    map.idx_v.push_back(model.idx_vs[j]);
    map.nq.push_back(model.nqs[j]);
    map.joint.push_back((int)j);
  }
  // The regressor has one block of ten columns per Pinocchio joint (universe
  // excluded), in Pinocchio's joint order; kinodyn's blocks follow its DoFs.
  if ((size_t)model.njoints - 1 != n)
  {
    std::cerr << "error: Pinocchio has " << model.njoints - 1 << " joints, kinodyn " << n
              << " DoFs: the regressor blocks cannot be mapped one to one\n";
    return 2;
  }
  {
    bool same = true;
    for (size_t i = 0; i < n; i++)
      same &= map.joint[i] == (int)i + 1 && map.idx_v[i] == (int)i;
    std::cerr << "  Pinocchio joint order " << (same ? "= kinodyn's" : "differs from kinodyn's (mapped by name)")
              << ":";
    for (pin::JointIndex j = 1; j < (pin::JointIndex)model.njoints; j++)
      std::cerr << " " << model.names[j];
    std::cerr << "\n";
  }

  // Inputs in Pinocchio's layout, built once (not timed).
  std::vector<VectorXd> Q, V, A, T;
  for (size_t k = 0; k < count; k++)
  {
    VectorXd q = pin::neutral(model), v(model.nv), a(model.nv), t(model.nv);
    for (size_t i = 0; i < n; i++)
    {
      if (map.nq[i] == 2)
      {
        q[map.idx_q[i]] = std::cos(s.q[k][i]);
        q[map.idx_q[i] + 1] = std::sin(s.q[k][i]);
      }
      else
        q[map.idx_q[i]] = s.q[k][i];
      v[map.idx_v[i]] = s.qd[k][i];
      a[map.idx_v[i]] = s.qdd[k][i];
      t[map.idx_v[i]] = s.tau[k][i];
    }
    Q.push_back(q);
    V.push_back(v);
    A.push_back(a);
    T.push_back(t);
  }
  const VectorXd zero = VectorXd::Zero(model.nv);
  pin::Data::Matrix6x J = pin::Data::Matrix6x::Zero(6, model.nv);
  // computeGeneralizedGravityDerivatives writes into a caller's matrix
  // ("must be first initialized with zeros": zeroed once; the results below
  // come from a second call on it, the state the timing loop sees).
  MatrixXd dg_dq = MatrixXd::Zero(model.nv, model.nv);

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
        out[i] = x[map.idx_v[i]];
      return out;
    };
    auto mat = [&](const MatrixXd & m, bool upper_only)
    {
      std::vector<double> out(n * n);
      for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++)
        {
          int a = map.idx_v[i], b = map.idx_v[j];
          if (upper_only && a > b)
            std::swap(a, b);
          out[i * n + j] = m(a, b);
        }
      return out;
    };
    double worst_y_pi = 0.0;
    for (size_t k = 0; k < count; k++)
    {
      o << (k ? "," : "") << "{";
      pin::forwardKinematics(model, data, Q[k]);
      pin::updateFramePlacement(model, data, frame);
      const pin::SE3 & x = data.oMf[frame];
      std::vector<double> pos(x.translation().data(), x.translation().data() + 3), rot(9);
      for (int e = 0; e < 9; e++)
        rot[e] = x.rotation()(e / 3, e % 3);
      o << "\"ee_pos\":";
      put(o, pos);
      o << ",\"ee_rot\":";
      put(o, rot);

      J.setZero();
      pin::computeFrameJacobian(model, data, Q[k], frame, pin::LOCAL_WORLD_ALIGNED, J);
      std::vector<double> jac(6 * n);
      for (int r = 0; r < 6; r++)
        for (size_t i = 0; i < n; i++)
          jac[r * n + i] = J(r, map.idx_v[i]);
      o << ",\"jacobian\":";
      put(o, jac);

      pin::forwardKinematics(model, data, Q[k], V[k], zero);
      const pin::Motion acc =
        pin::getFrameClassicalAcceleration(model, data, frame, pin::LOCAL_WORLD_ALIGNED);
      std::vector<double> jd(6);
      for (int e = 0; e < 6; e++)
        jd[e] = acc.toVector()[e];
      o << ",\"jdot_qd\":";
      put(o, jd);

      pin::crba(model, data, Q[k]);
      o << ",\"H\":";
      put(o, mat(data.M, true));
      pin::computeCoriolisMatrix(model, data, Q[k], V[k]);
      o << ",\"C\":";
      put(o, mat(data.C, false));
      pin::computeGeneralizedGravity(model, data, Q[k]);
      o << ",\"g\":";
      put(o, vec(data.g));
      pin::rnea(model, data, Q[k], V[k], A[k]);
      o << ",\"tau\":";
      put(o, vec(data.tau));
      pin::nonLinearEffects(model, data, Q[k], V[k]);
      o << ",\"nle\":";
      put(o, vec(data.nle));
      pin::aba(model, data, Q[k], V[k], T[k]);
      o << ",\"fd_qdd\":";
      put(o, vec(data.ddq));

      // Derivatives, each called twice in a row and the second call's values
      // written: the timing loop calls them on the state the previous call
      // left (nothing is zeroed in between), so that state is checked too.
      for (int twice = 0; twice < 2; twice++)
        pin::computeGeneralizedGravityDerivatives(model, data, Q[k], dg_dq);
      o << ",\"dg_dq\":";
      put(o, mat(dg_dq, false));
      for (int twice = 0; twice < 2; twice++)
        pin::computeRNEADerivatives(model, data, Q[k], V[k], A[k]);
      o << ",\"dtau_dq\":";
      put(o, mat(data.dtau_dq, false));
      o << ",\"dtau_dqd\":";
      put(o, mat(data.dtau_dv, false));
      for (int twice = 0; twice < 2; twice++)
        pin::computeMinverse(model, data, Q[k]);
      o << ",\"Minv\":";
      put(o, mat(data.Minv, true));
      for (int twice = 0; twice < 2; twice++)
        pin::computeABADerivatives(model, data, Q[k], V[k], T[k]);
      o << ",\"dqdd_dq\":";
      put(o, mat(data.ddq_dq, false));
      o << ",\"dqdd_dqd\":";
      put(o, mat(data.ddq_dv, false));
      o << ",\"dqdd_dtau\":";
      put(o, mat(data.Minv, true));

      // Joint torque regressor, n x 10n, rows and blocks in kinodyn order.
      const MatrixXd & Y = pin::computeJointTorqueRegressor(model, data, Q[k], V[k], A[k]);
      std::vector<double> y(n * 10 * n);
      for (size_t i = 0; i < n; i++)
        for (size_t b = 0; b < n; b++)
          for (int p = 0; p < 10; p++)
            y[(i * n + b) * 10 + p] = Y(map.idx_v[i], 10 * (map.joint[b] - 1) + p);
      o << ",\"Y\":";
      put(o, y);
      // Self-check: Y pi = rnea (pi from model.inertias[j].toDynamicParameters()).
      {
        VectorXd pi(10 * (model.njoints - 1));
        for (pin::JointIndex j = 1; j < (pin::JointIndex)model.njoints; j++)
          pi.segment<10>(10 * (j - 1)) = model.inertias[j].toDynamicParameters();
        const VectorXd t = Y * pi;
        pin::rnea(model, data, Q[k], V[k], A[k]);
        worst_y_pi = std::max(worst_y_pi, (t - data.tau).cwiseAbs().maxCoeff() /
                                            std::max(1.0, data.tau.cwiseAbs().maxCoeff()));
      }
      o << "}";
    }
    o << "]}\n";
    std::fprintf(stderr, "  Pinocchio: Y(q, v, a) pi vs rnea, worst over the samples: %.1e\n", worst_y_pi);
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
    {"fk", "forwardKinematics(q) + updateFramePlacement",
     [&](size_t k)
     {
       pin::forwardKinematics(model, data, Q[k]);
       return pin::updateFramePlacement(model, data, frame).translation()[0];
     }},
    {"jacobian", "computeFrameJacobian(LOCAL_WORLD_ALIGNED)",
     [&](size_t k)
     {
       pin::computeFrameJacobian(model, data, Q[k], frame, pin::LOCAL_WORLD_ALIGNED, J);
       return J(0, 0);
     }},
    {"fk_jacobian", "computeFrameJacobian(LOCAL_WORLD_ALIGNED) (it also leaves oMf[frame])",
     [&](size_t k)
     {
       pin::computeFrameJacobian(model, data, Q[k], frame, pin::LOCAL_WORLD_ALIGNED, J);
       return J(0, 0) + data.oMf[frame].translation()[0];
     }},
    {"jdot_qd", "forwardKinematics(q, v, 0) + getFrameClassicalAcceleration(LOCAL_WORLD_ALIGNED)",
     [&](size_t k)
     {
       pin::forwardKinematics(model, data, Q[k], V[k], zero);
       return pin::getFrameClassicalAcceleration(model, data, frame, pin::LOCAL_WORLD_ALIGNED)
         .linear()[0];
     }},
    {"mass_matrix", "crba (upper triangle)",
     [&](size_t k) { return pin::crba(model, data, Q[k])(0, 0); }},
    {"coriolis", "computeCoriolisMatrix",
     [&](size_t k) { return pin::computeCoriolisMatrix(model, data, Q[k], V[k])(0, 0); }},
    {"gravity", "computeGeneralizedGravity",
     [&](size_t k) { return pin::computeGeneralizedGravity(model, data, Q[k])[0]; }},
    {"inverse_dynamics", "rnea",
     [&](size_t k) { return pin::rnea(model, data, Q[k], V[k], A[k])[0]; }},
    {"nonlinear_effects", "nonLinearEffects",
     [&](size_t k) { return pin::nonLinearEffects(model, data, Q[k], V[k])[0]; }},
    {"forward_dynamics", "aba",
     [&](size_t k) { return pin::aba(model, data, Q[k], V[k], T[k])[0]; }},
    {"gravity_derivatives", "computeGeneralizedGravityDerivatives",
     [&](size_t k)
     {
       pin::computeGeneralizedGravityDerivatives(model, data, Q[k], dg_dq);
       return dg_dq(0, 0);
     }},
    {"inverse_dynamics_derivatives", "computeRNEADerivatives (also leaves M's upper triangle)",
     [&](size_t k)
     {
       pin::computeRNEADerivatives(model, data, Q[k], V[k], A[k]);
       return data.dtau_dq(0, 0) + data.dtau_dv(0, 0);
     }},
    {"inverse_mass_matrix", "computeMinverse (upper triangle only)",
     [&](size_t k) { return pin::computeMinverse(model, data, Q[k])(0, 0); }},
    {"forward_dynamics_derivatives", "computeABADerivatives (Minv: upper triangle only)",
     [&](size_t k)
     {
       pin::computeABADerivatives(model, data, Q[k], V[k], T[k]);
       return data.ddq_dq(0, 0) + data.ddq_dv(0, 0) + data.Minv(0, 0);
     }},
    {"regressor", "computeJointTorqueRegressor",
     [&](size_t k)
     { return pin::computeJointTorqueRegressor(model, data, Q[k], V[k], A[k])(0, 0); }},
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
    // Batch size: about 2 ms per batch; warm up 300 ms; then batches for
    // measure_ms; the median of the per-call means of the batches.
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
