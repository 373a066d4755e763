! Fortran 2008 module suspension_closure: the slurry viscosity closures mu_s(c) = mu0 mu_r(c)
! of the suspension library, over its C API (suspension/closure.h) through ISO_C_BINDING.
!
!   use suspension_closure
!   type(suspension_law) :: law
!   integer :: ierr
!   real(8) :: mu, dmu
!   ierr = suspension_make('maron-pierce', 0.77d0, 2.0d0, law)
!   ierr = suspension_eval(law, 0.3d0, mu, dmu)      ! 2.68402, 11.4214
!   if (ierr /= SUSPENSION_OK) print *, suspension_last_error()
!   call suspension_close(law)
!
! Build: gfortran prog.f90 $(pkg-config --cflags --libs suspension-fortran)
! Every integer function returns SUSPENSION_OK (0) or a SUSPENSION_ERROR_* code with a message
! from suspension_last_error(); outputs are written only on success. See
! libsuspension/src/closure/README.md ("Fortran") for the contract of each call.
module suspension_closure
  use, intrinsic :: iso_c_binding, only: c_int, c_double, c_size_t, c_ptr, c_char, &
                                         c_null_ptr, c_null_char, c_associated, c_f_pointer
  implicit none
  private

  integer, parameter, public :: SUSPENSION_OK = 0
  integer, parameter, public :: SUSPENSION_ERROR_ARGUMENT = 1
  integer, parameter, public :: SUSPENSION_ERROR_DOMAIN = 2
  integer, parameter, public :: SUSPENSION_ERROR_FILE = 3
  integer, parameter, public :: SUSPENSION_ERROR_INTERNAL = 4

  ! A closure; made by suspension_make or suspension_open, freed by suspension_close.
  type, public :: suspension_law
    type(c_ptr) :: handle = c_null_ptr
  end type suspension_law

  public :: suspension_make, suspension_open, suspension_close, suspension_eval, &
            suspension_eval_n, suspension_regularize, suspension_c_star, suspension_c_cap, &
            suspension_valid_range, suspension_dimension, suspension_model, &
            suspension_last_error

  interface
    integer(c_int) function c_open(path, out) bind(c, name='suspension_closure_open')
      import :: c_int, c_char, c_ptr
      character(kind=c_char), intent(in) :: path(*)
      type(c_ptr), intent(out) :: out
    end function
    integer(c_int) function c_make(model, c_star, A, out) bind(c, name='suspension_closure_make')
      import :: c_int, c_char, c_ptr, c_double
      character(kind=c_char), intent(in) :: model(*)
      real(c_double), value :: c_star, A
      type(c_ptr), intent(out) :: out
    end function
    integer(c_int) function c_regularize(law, c_cap) bind(c, name='suspension_closure_regularize')
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: law
      real(c_double), value :: c_cap
    end function
    integer(c_int) function c_eval(law, c, mu, dmu) bind(c, name='suspension_closure_eval')
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: law
      real(c_double), value :: c
      real(c_double), intent(out) :: mu, dmu
    end function
    integer(c_int) function c_eval_n(law, c, n, mu, dmu) bind(c, name='suspension_closure_eval_n')
      import :: c_int, c_ptr, c_double, c_size_t
      type(c_ptr), value :: law
      real(c_double), intent(in) :: c(*)
      integer(c_size_t), value :: n
      real(c_double), intent(inout) :: mu(*), dmu(*)
    end function
    integer(c_int) function c_c_star(law, c_star) bind(c, name='suspension_closure_c_star')
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: law
      real(c_double), intent(out) :: c_star
    end function
    integer(c_int) function c_c_cap(law, c_cap) bind(c, name='suspension_closure_c_cap')
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: law
      real(c_double), intent(out) :: c_cap
    end function
    integer(c_int) function c_valid_range(law, lo, hi) bind(c, name='suspension_closure_valid_range')
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: law
      real(c_double), intent(out) :: lo, hi
    end function
    integer(c_int) function c_dimension(law, dimension) bind(c, name='suspension_closure_dimension')
      import :: c_int, c_ptr
      type(c_ptr), value :: law
      integer(c_int), intent(out) :: dimension
    end function
    type(c_ptr) function c_model(law) bind(c, name='suspension_closure_model')
      import :: c_ptr
      type(c_ptr), value :: law
    end function
    type(c_ptr) function c_last_error() bind(c, name='suspension_last_error')
      import :: c_ptr
    end function
    subroutine c_close(law) bind(c, name='suspension_closure_close')
      import :: c_ptr
      type(c_ptr), value :: law
    end subroutine
    function c_strlen(s) bind(c, name='strlen') result(n)
      import :: c_ptr, c_size_t
      type(c_ptr), value :: s
      integer(c_size_t) :: n
    end function
  end interface

contains

  ! A Fortran string as a NUL-terminated C string (trailing blanks of the actual argument
  ! are kept: pass trim(name) if the variable is padded).
  pure function c_string(text) result(s)
    character(*), intent(in) :: text
    character(kind=c_char) :: s(len(text) + 1)
    integer :: i
    do i = 1, len(text)
      s(i) = text(i:i)
    end do
    s(len(text) + 1) = c_null_char
  end function

  ! A C string (owned by the library) copied into a Fortran string; '' for NULL.
  function f_string(p) result(text)
    type(c_ptr), intent(in) :: p
    character(:), allocatable :: text
    character(kind=c_char), pointer :: chars(:)
    integer :: i, n
    if (.not. c_associated(p)) then
      text = ''
      return
    end if
    n = int(c_strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate(character(n) :: text)
    do i = 1, n
      text(i:i) = chars(i)
    end do
  end function

  ! A closure by model name: 'einstein', 'mooney', 'maron-pierce', 'krieger-dougherty',
  ! 'eilers', 'thomas', 'zarraga', 'boyer'. c_star: critical concentration (ignored by
  ! einstein, thomas); A: Einstein coefficient, 2 in 2D, 2.5 in 3D (einstein, mooney,
  ! krieger-dougherty, eilers only). Any earlier closure in law is not freed.
  integer function suspension_make(model, c_star, A, law) result(ierr)
    character(*), intent(in) :: model
    real(c_double), intent(in) :: c_star, A
    type(suspension_law), intent(inout) :: law
    type(c_ptr) :: out
    out = c_null_ptr
    ierr = int(c_make(c_string(model), c_star, A, out))
    if (ierr == SUSPENSION_OK) law%handle = out
  end function

  ! Read a closure file (YAML).
  integer function suspension_open(path, law) result(ierr)
    character(*), intent(in) :: path
    type(suspension_law), intent(inout) :: law
    type(c_ptr) :: out
    out = c_null_ptr
    ierr = int(c_open(c_string(path), out))
    if (ierr == SUSPENSION_OK) law%handle = out
  end function

  ! Free a closure (a law never made is allowed) and reset the handle.
  subroutine suspension_close(law)
    type(suspension_law), intent(inout) :: law
    call c_close(law%handle)
    law%handle = c_null_ptr
  end subroutine

  ! mu_r(c) and dmu_r/dc (dimensionless); SUSPENSION_ERROR_DOMAIN for c < 0, NaN, inf or
  ! c >= c* without a regularisation.
  integer function suspension_eval(law, c, mu, dmu) result(ierr)
    type(suspension_law), intent(in) :: law
    real(c_double), intent(in) :: c
    real(c_double), intent(out) :: mu, dmu
    ierr = int(c_eval(law%handle, c, mu, dmu))
  end function

  ! The same for every c(i); mu and dmu need at least size(c) entries (else
  ! SUSPENSION_ERROR_ARGUMENT). Stops at the first bad c, whose index (0-based, as in C) the
  ! message names; the entries before it are written.
  integer function suspension_eval_n(law, c, mu, dmu) result(ierr)
    type(suspension_law), intent(in) :: law
    real(c_double), intent(in) :: c(:)
    real(c_double), intent(inout) :: mu(:), dmu(:)
    real(c_double), allocatable :: c_copy(:), mu_copy(:), dmu_copy(:)
    if (size(mu) < size(c) .or. size(dmu) < size(c)) then
      ierr = SUSPENSION_ERROR_ARGUMENT
      return
    end if
    ! Contiguous copies: c, mu, dmu may be array sections with strides.
    c_copy = c
    mu_copy = mu(1:size(c))
    dmu_copy = dmu(1:size(c))
    ierr = int(c_eval_n(law%handle, c_copy, int(size(c), c_size_t), mu_copy, dmu_copy))
    mu(1:size(c)) = mu_copy
    dmu(1:size(c)) = dmu_copy
  end function

  ! Continue the law past c_cap (0 < c_cap < c*) by its tangent line (C1, finite).
  integer function suspension_regularize(law, c_cap) result(ierr)
    type(suspension_law), intent(inout) :: law
    real(c_double), intent(in) :: c_cap
    ierr = int(c_regularize(law%handle, c_cap))
  end function

  ! c* (huge: +inf for einstein and thomas; a table's last c).
  integer function suspension_c_star(law, c_star) result(ierr)
    type(suspension_law), intent(in) :: law
    real(c_double), intent(out) :: c_star
    ierr = int(c_c_star(law%handle, c_star))
  end function

  ! The regularisation cap (+inf when not regularised).
  integer function suspension_c_cap(law, c_cap) result(ierr)
    type(suspension_law), intent(in) :: law
    real(c_double), intent(out) :: c_cap
    ierr = int(c_c_cap(law%handle, c_cap))
  end function

  ! Where the closure holds, lo <= c <= hi: a file's valid_range, else [0, c*) (hi = +inf
  ! for einstein and thomas, which have no c*).
  integer function suspension_valid_range(law, lo, hi) result(ierr)
    type(suspension_law), intent(in) :: law
    real(c_double), intent(out) :: lo, hi
    ierr = int(c_valid_range(law%handle, lo, hi))
  end function

  ! 2 (c an area fraction of discs) or 3 (a volume fraction of spheres).
  integer function suspension_dimension(law, dimension) result(ierr)
    type(suspension_law), intent(in) :: law
    integer, intent(out) :: dimension
    integer(c_int) :: d
    ierr = int(c_dimension(law%handle, d))
    if (ierr == SUSPENSION_OK) dimension = int(d)
  end function

  ! The model name ('maron-pierce', ..., 'tabulated'); '' for a law never made.
  function suspension_model(law) result(name)
    type(suspension_law), intent(in) :: law
    character(:), allocatable :: name
    name = f_string(c_model(law%handle))
  end function

  ! The message of the last failure in this thread ('' if none), e.g.
  ! "suspension_closure_eval: closure 'maron-pierce': c = 0.8 is outside its domain ...".
  function suspension_last_error() result(message)
    character(:), allocatable :: message
    message = f_string(c_last_error())
  end function

end module suspension_closure
