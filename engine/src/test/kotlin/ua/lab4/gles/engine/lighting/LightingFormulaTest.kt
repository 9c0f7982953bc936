package ua.lab4.gles.engine.lighting

import kotlin.math.pow
import kotlin.random.Random
import org.joml.Vector3d
import org.joml.Vector3f
import org.joml.Vector3fc
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.testing.SeparateFormulas

/**
 * The formula model says what the shader computes: read as arithmetic here (each term's coefficient times its
 * factors, F(D) from its definition, C and Ca from theirs), it gives LightingModel's colour (the CPU reference of
 * phong.frag) for random controls, switches and points.
 */
class LightingFormulaTest {
    @Test
    fun `the four modes' formulas`() {
        val pyramid = LightingFormula.of(LightingControls.of(Lighting.PYRAMID))
        assertEquals(listOf(TermKind.AMBIENT, TermKind.DIFFUSE, TermKind.SPECULAR), pyramid.terms.map { it.kind })
        assertEquals(FormulaTerm(TermKind.SPECULAR, 0.3f, 200f), pyramid.terms[2])
        assertTrue(pyramid.dimmed)
        assertEquals(
            listOf(FormulaDefinition.Attenuation(0.2f), FormulaDefinition.Light(2f, LightingControls.WHITE)),
            pyramid.definitions
        )
        val specular = LightingFormula.of(LightingControls.of(Lighting.SPECULAR))
        assertEquals(listOf(TermKind.AMBIENT, TermKind.SPECULAR), specular.terms.map { it.kind })
        assertEquals(false, specular.dimmed)
        assertEquals(emptyList<FormulaDefinition>(), specular.definitions, "white light of intensity 1, F = 1")
        val cubes = LightingFormula.of(LightingControls.of(Lighting.NINE_CUBES))
        assertTrue(FormulaDefinition.AmbientIsLight in cubes.definitions)
    }

    @Test
    fun `no term is black, and F(D) is not stated then`() {
        val none = LightingControls.of(Lighting.DIFFUSE).copy(ambientOn = false, diffuseOn = false)
        val formula = LightingFormula.of(none)
        assertEquals(emptyList<FormulaTerm>(), formula.terms)
        assertEquals(false, formula.dimmed)
        assertEquals(0.0, shaded(formula, SAMPLE).length(), 0.0)
        assertEquals(0.0, reference(none, SAMPLE).length(), 0.0)
    }

    @Test
    fun `the general formula has every term, symbols and F(D) on all of them`() {
        val g = LightingFormula.GENERAL
        assertEquals(TermKind.entries, g.terms.map { it.kind })
        assertTrue(g.terms.all { it.coefficient == null && it.exponent == null } && g.dimmed)
        assertEquals(listOf(FormulaDefinition.Attenuation(null)), g.definitions)
    }

    @Test
    fun `read as arithmetic, the formula gives the shader's colour`() {
        val random = Random(24)
        repeat(500) {
            val c = randomControls(random)
            val point = Point(
                Vector3d(random.nextDouble(-1.0, 1.0), 0.0, random.nextDouble(-1.0, 1.0)),
                Vector3d(random.nextDouble(-3.0, 3.0), random.nextDouble(0.1, 3.0), random.nextDouble(-3.0, 3.0)),
                Vector3d(random.nextDouble(-3.0, 3.0), random.nextDouble(0.5, 4.0), random.nextDouble(-3.0, 3.0)),
                Vector3f(random.nextFloat(), random.nextFloat(), random.nextFloat())
            )
            val expected = reference(c, point)
            val actual = shaded(LightingFormula.of(c), point)
            assertTrue(expected.distance(actual) < 1e-5, "$c at $point: shader $expected, formula $actual")
        }
    }

    private class Point(val at: Vector3d, val light: Vector3d, val eye: Vector3d, val surface: Vector3fc) {
        override fun toString() = "point $at, light $light, eye $eye, surface $surface"
    }

    private fun reference(c: LightingControls, p: Point): Vector3d =
        LightingModel.shade(c.toLighting(), p.at, UP, p.light, p.eye, c.surfaceColor ?: p.surface)

    /** The formula's own arithmetic: only its data, no LightingControls. */
    private fun shaded(f: LightingFormula, p: Point): Vector3d {
        val light = f.definitions.filterIsInstance<FormulaDefinition.Light>().firstOrNull()
        val c = light?.let { Vector3d(it.color).mul(it.intensity.toDouble()) } ?: Vector3d(1.0)
        val ca = if (FormulaDefinition.AmbientIsLight in f.definitions) Vector3d(c) else Vector3d(1.0)
        val cp = f.definitions.filterIsInstance<FormulaDefinition.Surface>().firstOrNull()?.color ?: p.surface
        val cosTheta = SeparateFormulas.cosTheta(p.at, UP, p.light)
        val cosAlpha = SeparateFormulas.cosAlpha(p.at, UP, p.light, p.eye)
        val sum = Vector3d()
        for (t in f.terms) {
            val k = t.coefficient!!.toDouble()
            when (t.kind) {
                TermKind.AMBIENT -> sum.add(Vector3d(ca).mul(Vector3d(cp)).mul(k))
                TermKind.DIFFUSE -> sum.add(Vector3d(c).mul(Vector3d(cp)).mul(k * cosTheta))
                TermKind.SPECULAR -> sum.add(Vector3d(c).mul(k * cosAlpha.pow(t.exponent!!.toDouble())))
            }
        }
        if (!f.dimmed) return sum
        val kq = f.definitions.filterIsInstance<FormulaDefinition.Attenuation>().single().kq!!.toDouble()
        return sum.mul(1.0 / (1.0 + kq * p.light.distanceSquared(p.at)))
    }

    private fun randomControls(r: Random) = LightingControls(
        ka = r.nextFloat(), kd = r.nextFloat(), ks = r.nextFloat(),
        shininess = 1f + r.nextFloat() * 300f, kq = if (r.nextInt(4) == 0) 0f else r.nextFloat() * 2f,
        intensity = r.nextFloat() * 5f,
        ambientOn = r.nextBoolean(), diffuseOn = r.nextBoolean(), specularOn = r.nextBoolean(),
        attenuationOn = r.nextBoolean(),
        lightColor = Vector3f(r.nextFloat(), r.nextFloat(), r.nextFloat()),
        surfaceColor = if (r.nextBoolean()) Vector3f(r.nextFloat(), r.nextFloat(), r.nextFloat()) else null,
        ambientFollowsLight = r.nextBoolean()
    )

    private companion object {
        val UP = Vector3d(0.0, 1.0, 0.0)
        val SAMPLE = Point(Vector3d(), Vector3d(0.0, 1.0, 0.0), Vector3d(0.0, 2.0, 1.0), Vector3f(0.5f))
    }
}
