// Copyright (c) 2026 The Surface_mesh_vtp_geodesic authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : The Surface_mesh_vtp_geodesic developers
//
// Runs many independent fields, one task per field, on the threads of a TBB
// arena.  Each thread makes one worker (a propagation engine and its result
// buffers) the first time it takes a field and reuses it for the next ones:
// memory grows with the threads, not with the fields.  Without TBB
// (CGAL_LINKED_WITH_TBB undefined) one worker runs every field in turn.

#ifndef CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_PARALLEL_FIELDS_H
#define CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_PARALLEL_FIELDS_H

#include <CGAL/disable_warnings.h>

#include <cstddef>
#include <memory>
#include <mutex>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>
#endif

namespace CGAL {
namespace Surface_mesh_vtp_geodesics_3 {
namespace internal {

// The threads a batch may use: `requested`, or every core if 0; one without TBB.
inline std::size_t batch_threads(std::size_t requested)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(requested == 0) return static_cast<std::size_t>(tbb::this_task_arena::max_concurrency());
  return requested;
#else
  (void)requested;
  return 1;
#endif
}

// Calls run_field(worker, k) for every k in [0, count), and progress(done,
// count) after each field (one call at a time, `done` increasing).  Then
// calls finish(worker) for each worker, on the calling thread.  Returns the
// number of workers made.
template <class MakeWorker, class RunField, class Progress, class Finish>
std::size_t run_fields(std::size_t count, std::size_t threads, const MakeWorker& make_worker,
                       const RunField& run_field, const Progress& progress, const Finish& finish)
{
  typedef typename decltype(make_worker())::element_type Worker;   // make_worker() returns a unique_ptr
  std::mutex progress_mutex;
  std::size_t done = 0;
  auto field_done = [&]() {
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress(++done, count);
  };
  std::size_t workers_made = 0;
#ifdef CGAL_LINKED_WITH_TBB
  tbb::enumerable_thread_specific<std::unique_ptr<Worker> > workers;
  tbb::task_arena arena(static_cast<int>(batch_threads(threads)));
  arena.execute([&]() {
    // One field per task: fields take long and unequal times.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1), [&](const tbb::blocked_range<std::size_t>& r) {
      std::unique_ptr<Worker>& w = workers.local();
      if(!w) w = make_worker();
      for(std::size_t k = r.begin(); k != r.end(); ++k) {
        run_field(*w, k);
        field_done();
      }
    }, tbb::simple_partitioner());
  });
  for(std::unique_ptr<Worker>& w : workers)
    if(w) { finish(*w); ++workers_made; }
#else
  (void)threads;
  if(count > 0) {
    std::unique_ptr<Worker> w = make_worker();
    for(std::size_t k = 0; k < count; ++k) {
      run_field(*w, k);
      field_done();
    }
    finish(*w);
    workers_made = 1;
  }
#endif
  return workers_made;
}

} // namespace internal
} // namespace Surface_mesh_vtp_geodesics_3
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_VTP_GEODESIC_INTERNAL_PARALLEL_FIELDS_H
