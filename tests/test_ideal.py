"""derive/ideal.py, the one decision procedure of proof.prove and the audit:
trig -> polynomial (addition and multiple-angle formulas), Groebner normal form."""
import pytest
import sympy as sp

from derive import audit, ideal, proof

x, y = sp.symbols("x y", real=True)
k = sp.Matrix(sp.symbols("k0:3", real=True))
UNIT_K = ideal.Relation("|k|=1", k.dot(k) - 1)


@pytest.mark.parametrize("identity", [
    sp.sin(x) - 2 * sp.sin(x / 2) * sp.cos(x / 2),                            # double angle
    sp.cos(x) - (1 - 2 * sp.sin(x / 2)**2),
    sp.sin(x + y) - (sp.sin(x) * sp.cos(y) + sp.cos(x) * sp.sin(y)),          # addition
    sp.cos(x / 2 - y / 2) - (sp.cos(x / 2) * sp.cos(y / 2) + sp.sin(x / 2) * sp.sin(y / 2)),
    sp.sin(3 * x / 2) - (sp.sin(x) * sp.cos(x / 2) + sp.cos(x) * sp.sin(x / 2)),   # base angle x/2
    sp.sin(x / 3)**2 + sp.cos(x / 3)**2 - 1,
    sp.sin(x) / x - 2 * sp.sin(x / 2) * sp.cos(x / 2) / x,                    # x outside sin/cos stays x
])
def test_trig_identities_reduce_to_zero(identity):
    assert ideal.is_zero(identity)


@pytest.mark.parametrize("non_identity", [
    sp.sin(x) - sp.sin(x / 2),
    sp.cos(x + y) - (sp.cos(x) * sp.cos(y) + sp.sin(x) * sp.sin(y)),          # wrong sign
    sp.sin(x)**2 - sp.sin(x),
])
def test_non_identities_keep_a_non_zero_normal_form(non_identity):
    assert not ideal.is_zero(non_identity)


def test_side_conditions_are_used_only_when_given():
    assert ideal.is_zero(k.dot(k)**2 - 1, [UNIT_K])
    assert not ideal.is_zero(k.dot(k)**2 - 1)


def test_labels_and_inverse_map_describe_the_relations():
    nf = ideal.normal_forms([sp.sin(x) - sp.sin(x / 2)], [UNIT_K])
    assert nf.labels == ["|k|=1", "cos^2(x/2)+sin^2(x/2)=1", "double-angle formulas for x"]
    (rem,) = nf.remainders
    assert sp.simplify(rem.xreplace(nf.inverse) - (sp.sin(x) - sp.sin(x / 2))) == 0
    assert ideal.normal_forms([sp.cos(y)]).labels == ["cos^2(y)+sin^2(y)=1"]


@pytest.mark.parametrize("outside", [sp.atan2(y, x), sp.sin(x**2), sp.sin(x + 1), sp.cos(sp.pi * x)])
def test_outside_the_polynomial_class_raises_ideal_error(outside):
    with pytest.raises(ideal.IdealError, match="cannot turn"):
        ideal.normal_forms([outside])


def test_prove_and_the_audit_share_the_procedure(monkeypatch):
    calls = []
    real = ideal.normal_forms

    def spy(*args, **kwargs):
        calls.append(args[0])
        return real(*args, **kwargs)

    monkeypatch.setattr(ideal, "normal_forms", spy)
    identity = (sp.sin(x + y), sp.sin(x) * sp.cos(y) + sp.cos(x) * sp.sin(y))
    proof.prove("addition formula", *identity, ledger=proof.Ledger())
    assert audit.check(97, "addition formula", *identity)[0]
    assert len(calls) == 2
    with pytest.raises(proof.DerivationError, match="does not hold"):
        proof.prove("wrong sign", sp.cos(x + y), sp.cos(x) * sp.cos(y) + sp.sin(x) * sp.sin(y),
                    ledger=proof.Ledger())
