/*!
\ingroup PkgSurfaceMeshVtpGeodesicConcepts

\cgalConcept

The concept `SurfaceMeshVtpGeodesicTraits_3` describes the types, constructions
and tolerances required by the traits parameter of `CGAL::Surface_mesh_vtp_geodesic`.

The propagation reads the geometry of the mesh exactly once: when the class is
constructed it lays out every face in the frames of its three edges with
`Compute_triangle_layout_2`. It stores the layouts as `FT`, and everything
after that is arithmetic on `FT` and `CGAL::sqrt()`. Every pruning decision
compares path lengths with `Path_length_comparison`: with the relative margin
`relative_distance_tolerance()` in the default model, in interval arithmetic in
the filtered one. Three tags select the variant of the algorithm at compile
time: the rule set (`Pruning_rules`), the secondary merger (`Secondary_merge`)
and the wavefront management (`Wavefront_management`). The traits class is
held by value.

\cgalRefines{CopyConstructible}

It must also be default constructible if no traits object is passed to the constructor.

\cgalHasModel `CGAL::Surface_mesh_vtp_geodesic_traits<K, PruningRules, SecondaryMerge, WavefrontManagement>`
\cgalHasModel `CGAL::Surface_mesh_vtp_geodesic_filtered_traits<K, PruningRules, SecondaryMerge, WavefrontManagement>`
*/
class SurfaceMeshVtpGeodesicTraits_3
{
public:

/// \name Types
/// @{

  /// The number type. It must be a floating-point type: `CGAL::sqrt()`,
  /// `CGAL::to_double()` and `std::numeric_limits<FT>::infinity()` must be
  /// defined for it: `double` (both recommended kernels), `long double` or
  /// `CGAL::Gmpfr`. An exact number type (`Algebraic_structure_traits<FT>::Is_exact`)
  /// or one without a square root is refused at compile time by `CGAL::Surface_mesh_vtp_geodesic`.
  typedef unspecified_type FT;

  /// The 3D point type. The points of the vertex point map are converted to it with
  /// `CGAL::Cartesian_converter` if they are of another kernel (an exact one, say), and the
  /// points the class returns are converted back.
  typedef unspecified_type Point_3;

  /// The pruning rule set tag, one of (in `CGAL::Surface_mesh_vtp_geodesics_3`)
  /// - `Vtp_pruning`: VTP, the default;
  /// - `Chen_han_pruning`: VTP-CH, one angle one split and checking with vertices (ICH's rules);
  /// - `Mmp_trimming`: VTP-MMP, MMP's window trimming on every edge alone;
  /// - `Vtp_trimming`: VTP-Trimming, VTP with MMP's trimming where two windows overlap;
  /// - `Exhaustive_pruning`: VTP-Exhaustive, the pairwise checks on every pair;
  /// - `Without_rule_1_pruning` and `Without_rules_2_3_pruning`: the ablations of the paper's Fig. 12;
  /// - `Mmp_approximation`: VTP's rules with MMP's approximation (`epsilon_rel` 1e-3) by default.
  ///
  /// Each derives from `Vtp_pruning` and has the `static constexpr bool` switches
  /// `rule_1`, `rules_2_3`, `exhaustive`, `checking_with_vertices`, `one_angle_one_split`,
  /// `pairwise_trimming` and `edge_trimming`, the `static constexpr double default_approximation`
  /// (the `epsilon_rel` of `propagate()` without an `approximation` parameter), and a
  /// `static const char* name()`. The class checks at compile time that `rule_1` is a `const bool`.
  /// Every exact rule set gives the same distances; they differ in windows propagated, memory and
  /// time (see the manual, "Choosing a Rule Set and a Kernel").
  typedef unspecified_type Pruning_rules;

  /// The secondary merger tag: `CGAL::Surface_mesh_vtp_geodesics_3::Order_free_merge` (VTP,
  /// the default) or `Order_preserving_merge` (OPVTP), with a `static constexpr bool
  /// order_preserving` and a `static const char* name()`.
  typedef unspecified_type Secondary_merge;

  /// The wavefront management tag: `CGAL::Surface_mesh_vtp_geodesics_3::Vertex_sorted_management`
  /// (VTP, the default) or `Face_sorted_management` (FTP), with a `static constexpr bool
  /// face_sorted` and a `static const char* name()`.
  typedef unspecified_type Wavefront_management;

  /// The planar layout of a triangle \f$ ABC \f$ in the frame of its edge \f$ AB \f$:
  /// a struct with public members `FT length`, `FT apex_x` and `FT apex_y`, such that
  /// \f$ A = (0,0) \f$, \f$ B = (\mathrm{length}, 0) \f$ and \f$ C = (\mathrm{apex\_x}, \mathrm{apex\_y}) \f$,
  /// with `apex_y >= 0`. The default model uses
  /// `CGAL::Surface_mesh_vtp_geodesics_3::Triangle_layout_2<FT>`.
  typedef unspecified_type Triangle_layout_2;

/// @}

/// \name Constructions
/// @{

  /// Function object type that provides
  /// `Triangle_layout_2 operator()(const Point_3& a, const Point_3& b, const Point_3& c, const FT& scale) const`,
  /// which returns the layout of the triangle `abc` in the frame of the edge `ab`, scaled by
  /// `scale`. The package passes a power of two that brings the largest edge vector component
  /// of the mesh into [1/2, 1), so the products of coordinates neither overflow nor underflow;
  /// the model must scale the points (or the edge vectors) before multiplying coordinates.
  /// If `a` and `b` coincide, the returned `length` is `0`, `apex_x` is `0` and
  /// `apex_y` is the distance from `a` to `c`.
  ///
  /// The default model, `CGAL::Surface_mesh_vtp_geodesics_3::Compute_triangle_layout_2<K>`,
  /// computes `apex_x` and `apex_y` from the dot and the cross product of the edge
  /// vectors, which stays accurate for needle triangles. It uses the following
  /// kernel functors:
  /// - `Kernel::Construct_vector_3`
  /// - `Kernel::Construct_scaled_vector_3`
  /// - `Kernel::Construct_difference_of_vectors_3`
  /// - `Kernel::Compute_scalar_product_3`
  /// - `Kernel::Construct_cross_product_vector_3`
  /// - `Kernel::Compute_squared_length_3`
  typedef unspecified_type Compute_triangle_layout_2;

  /// The predicate every pruning decision goes through: `bool shorter(FT a, FT b) const`,
  /// true if a path of length `a` is shorter than one of length `b` by more than rounding, and
  /// `bool shorter_via(FT a, FT s, FT b) const`, the same for `a + sqrt(s)`, and
  /// `FT tie_width(FT b) const`, the largest amount by which a length may fall below `b` and still
  /// tie with it (window trimming cuts where one window is shorter by more). A window is pruned only
  /// where it returns true, so a model may answer false wherever it is unsure (a filtered
  /// predicate's safe branch): that prunes less and costs time, never correctness. It must answer
  /// true for clear wins, which also stop windows from going round a closed surface.
  /// The default model compares with the margin `relative_distance_tolerance()`; the filtered
  /// model uses `CGAL::Surface_mesh_vtp_geodesics_3::Interval_path_length_comparison<FT>`,
  /// which decides in interval arithmetic and answers false where the interval comparison is
  /// uncertain.
  typedef unspecified_type Path_length_comparison;

  /// Kernel functor constructing the points of locations, paths and isolines
  /// (`Kernel::Construct_barycenter_3`).
  typedef unspecified_type Construct_barycenter_3;

/// @}

/// \name Tolerances
/// Every tolerance is relative, so that scaling the mesh scales the distances exactly.
/// The propagation reads them once, when it is constructed. The default model
/// provides them as `static` member functions.
/// @{

  /// A propagated window shorter than this fraction of the length of its edge, and seen from
  /// its pseudo-source under an angle smaller than this (in radians), is dropped. The distance
  /// error of dropping it is of the order of the square of its width. Default model: `1e-12`.
  double relative_window_length_tolerance() const;

  /// A vertex closer than this fraction of the longest edge of a face to a source point in that
  /// face, or to the other end of a short edge, emits windows like a pseudo-source: the direction
  /// of a ray through it from a point that close is known only to rounding divided by their distance.
  /// Default model: `1e-7` for `double`, scaled by the square root of the machine epsilon of `FT`
  /// over that of `double`.
  double relative_vertex_proximity_tolerance() const;

  /// An edge more than this many times longer than the shortest edge at one of its ends is
  /// given, on both of its sides, in frames whose origin is that end: coordinates near a vertex
  /// are then known to rounding relative to the mesh's geometry there, not to the edge's length
  /// (faces 1e16 times longer than their neighbours' edges keep every digit).  Default model: `64`.
  double frame_anchor_ratio() const;

  /// Every pruning comparison `a < b` of the default model's `Path_length_comparison` is
  /// evaluated as `a < b * (1 - relative_distance_tolerance())`.
  /// A near-tie therefore never discards a window. The filtered model widens each length by
  /// half of it. Default model: `1e-11` for `double`, scaled by the machine epsilon of `FT`
  /// over that of `double` (as is `relative_window_length_tolerance()`).
  double relative_distance_tolerance() const;

  /// The relative angle excess above \f$ 2\pi \f$ beyond which an interior vertex is
  /// a saddle vertex and hence a pseudo-source.
  /// Default model: `1e-10`.
  double relative_saddle_angle_tolerance() const;

  /// A barycentric coordinate of a source or query location below this is set to 0:
  /// the point then lies on an edge, or is a vertex.
  /// Default model: `1e-12`.
  double barycentric_snapping_tolerance() const;

/// @}

/// \name Predicates
/// @{

  /// Returns `true` if an interior vertex whose incident face angles sum to
  /// `angle_sum` (in radians) is a saddle vertex. The default model returns
  /// `angle_sum > 2 * pi * (1 + relative_saddle_angle_tolerance())`.
  bool is_saddle_angle_sum(double angle_sum) const;

/// @}

/// \name Operations
/// For each of the above function object types `Func_obj_type`, a function
/// named `func_obj_type_object()` must exist.
/// @{

  /// Returns the layout functor.
  Compute_triangle_layout_2 compute_triangle_layout_2_object() const;

  /// Returns the path length comparison.
  Path_length_comparison path_length_comparison_object() const;

/// @}
};
