! Outside Fortran consumer of the installed package, built exactly as the README says:
!   gfortran consumer.f90 $(pkg-config --cflags --libs suspension-fortran)
! Run: consumer CLOSURE.yaml. Checks the issue's values, arrays, errors, file closures, the
! valid range and the dimension; exits non-zero on any mismatch.
program consumer
  use suspension_closure
  implicit none
  type(suspension_law) :: law, file_law
  integer :: ierr, dimension
  real(8) :: mu, dmu, lo, hi, c_star, s, inv_s
  real(8) :: c(4), mus(4), dmus(4)
  character(len=4096) :: path
  logical :: ok

  ok = .true.
  ierr = suspension_make('maron-pierce', 0.77d0, 2.0d0, law)
  call check(ierr == SUSPENSION_OK, 'suspension_make')
  ierr = suspension_eval(law, 0.3d0, mu, dmu)
  call check(ierr == SUSPENSION_OK, 'suspension_eval')
  print '(a, f8.5, a, f8.4)', 'Fortran consumer: mu_r(0.3) = ', mu, ', dmu_r/dc = ', dmu
  call check(abs(mu - 2.68402d0) < 5d-6 .and. abs(dmu - 11.4214d0) < 5d-5, 'values 2.68402, 11.4214')
  ! The same to the last bit as the closed form (1 - c/c*)^-2 evaluated as the library does
  ! (s = (c* - c)/c*, mu = (1/s)(1/s): laws.cpp).
  s = (0.77d0 - 0.3d0) / 0.77d0
  inv_s = 1d0 / s
  call check(mu == inv_s * inv_s, 'bit-exact maron-pierce')

  ! Arrays: every entry equals the scalar call, bit for bit.
  c = [0.0d0, 0.1d0, 0.3d0, 0.6d0]
  ierr = suspension_eval_n(law, c, mus, dmus)
  call check(ierr == SUSPENSION_OK, 'suspension_eval_n')
  ierr = suspension_eval(law, 0.6d0, mu, dmu)
  call check(mus(4) == mu .and. dmus(4) == dmu, 'eval_n equals eval')
  ! A bad entry: a domain error naming its (0-based) index; the entries before it written.
  c(3) = 0.9d0
  mus = -1
  ierr = suspension_eval_n(law, c, mus, dmus)
  call check(ierr == SUSPENSION_ERROR_DOMAIN, 'eval_n domain error')
  call check(index(suspension_last_error(), 'c[2]') > 0, 'message names c[2]: ' // suspension_last_error())
  call check(mus(2) > 1d0 .and. mus(3) == -1d0, 'entries before the bad one written, none after')

  ! Errors and the message as a Fortran string.
  ierr = suspension_eval(law, 0.8d0, mu, dmu)
  call check(ierr == SUSPENSION_ERROR_DOMAIN, 'c > c* is a domain error')
  call check(index(suspension_last_error(), 'c = 0.8') > 0, 'message: ' // suspension_last_error())
  ierr = suspension_make('maron-peirce', 0.77d0, 2.0d0, file_law)
  call check(ierr == SUSPENSION_ERROR_ARGUMENT, 'unknown model')
  call check(index(suspension_last_error(), 'maron-pierce') > 0, 'message lists the models')

  ! Where it holds, and the dimension.
  ierr = suspension_valid_range(law, lo, hi)
  call check(ierr == SUSPENSION_OK .and. lo == 0d0 .and. hi == 0.77d0, 'valid range [0, c*)')
  ierr = suspension_dimension(law, dimension)
  call check(ierr == SUSPENSION_OK .and. dimension == 2, 'maron-pierce made by name is 2D')
  call check(suspension_model(law) == 'maron-pierce', 'model name')
  ierr = suspension_regularize(law, 0.7d0)
  ierr = suspension_eval(law, 0.9d0, mu, dmu)
  call check(ierr == SUSPENSION_OK .and. mu > 0, 'regularised past c*')
  call suspension_close(law)

  ierr = suspension_make('boyer', 0.585d0, 0d0, law)
  ierr = suspension_eval(law, 0.3d0, mu, dmu)
  call check(abs(mu - 3.3127771d0) < 5d-8, 'boyer at 0.3')
  ierr = suspension_dimension(law, dimension)
  call check(dimension == 3, 'boyer is 3D')
  call suspension_close(law)

  ! A closure file.
  call get_command_argument(1, path)
  ierr = suspension_open(trim(path), file_law)
  call check(ierr == SUSPENSION_OK, 'suspension_open: ' // suspension_last_error())
  ierr = suspension_c_star(file_law, c_star)
  ierr = suspension_valid_range(file_law, lo, hi)
  call check(lo == 0.05d0 .and. hi == 0.6d0, 'the file''s valid_range')
  ierr = suspension_dimension(file_law, dimension)
  call check(dimension == 2, 'the file''s dimension')
  call suspension_close(file_law)
  call suspension_close(file_law)  ! closing twice is allowed (the handle was reset)
  ierr = suspension_open('/nonexistent.yaml', file_law)
  call check(ierr == SUSPENSION_ERROR_FILE, 'missing file')

  if (.not. ok) stop 1
  print '(a)', 'Fortran consumer passed'

contains

  subroutine check(condition, what)
    logical, intent(in) :: condition
    character(*), intent(in) :: what
    if (.not. condition) then
      print '(2a)', 'FAILED: ', what
      ok = .false.
    end if
  end subroutine

end program consumer
