package ua.lab4.gles.engine.lighting

import org.joml.Vector3fc

/**
 * One mode's formula as data, the one model that every rendering follows (the app's hint through [FormulaText], the
 * report's Word equations): what phong.frag computes, Cres = F(D)·(Ka·Ca·Cp + Kd·cosθ·C·Cp + Ks·cosᵖα·C).
 * [terms] are the switched-on terms in that order (no term: Cres = 0, black, as the shader gives with every
 * coefficient 0); [dimmed] says the sum is multiplied by F(D); [definitions] are what the symbols stand for
 * (F(D), C, Ca, Cp), stated only where they are not the plain case. A number left null is written as its symbol,
 * which gives the general formula ([GENERAL]).
 */
public data class LightingFormula(
    val terms: List<FormulaTerm>,
    val dimmed: Boolean,
    val definitions: List<FormulaDefinition>,
    /**
     * With [dimmed]: the ambient term stands outside F(D), Cres = Ka·Ca·Cp + F(D)·(Kd·cosθ·C·Cp + Ks·cosᵖα·C) (the
     * assignment's first formula, [AmbientPlacement.OUTSIDE_F]); false: F(D) multiplies the whole sum.
     */
    val ambientOutside: Boolean = false,
    /**
     * Each option's value whose part of the formula it states ([ModelOption.note]: Blinn-Phong's cosα = N·H, the
     * per-vertex blend); an option drawn at its default, or whose value states nothing, is at its default here.
     */
    val options: ModelChoices = ModelChoices.DEFAULT,
    /**
     * How many lights the sum runs over: past 1, Cres = Ka·Ca·Cp + Σ_j F(D_j)·(Kd·cosθ_j·C_j·Cp + Ks·cosᵖα_j·C_j),
     * the ambient term outside (the assignment's formula for several sources).
     */
    val lights: Int = 1
) {
    /**
     * The terms in brackets: what F(D) multiplies (all of them, or all but the ambient term when it stands outside)
     * and, with several lights, what Σ_j sums (all but the ambient term); empty when nothing is bracketed.
     */
    val grouped: List<FormulaTerm>
        get() = when {
            lights > 1 || (dimmed && ambientOutside) -> terms.filter { it.kind != TermKind.AMBIENT }
            dimmed -> terms
            else -> emptyList()
        }

    /** The terms before the brackets, each written as it stands: [terms] without [grouped]. */
    val ungrouped: List<FormulaTerm> get() = terms - grouped.toSet()

    public companion object {
        /** The general model with symbols, F(D) on every term, F(D) = 1/(1 + kq·D²): the report's formula (1). */
        public val GENERAL: LightingFormula = LightingFormula(
            TermKind.entries.map { FormulaTerm(it, coefficient = null, exponent = null) },
            dimmed = true,
            definitions = listOf(FormulaDefinition.Attenuation(kq = null))
        )

        /**
         * The formula [c] draws with [lights] lights, stating only what it uses: the switched-on terms with their
         * coefficients; F(D) when it dims (switched on with kq > 0, and some term inside it: with the ambient term
         * outside, a diffuse or specular one); the sum over j only when some term depends on the light (the ambient
         * term alone is the same for any number of lights: then [lights] is 1); C = I·colour unless the light is
         * white of intensity 1, only when a term (or Ca = C) uses C; Ca = C when the ambient follows the light and
         * the ambient term is on; Cp when the surface colour replaces the objects' own and a term uses Cp; the
         * options' parts ([ModelOption.note]) as drawn, with some term (black is black at any rate).
         */
        public fun of(c: LightingControls, lights: Int = 1): LightingFormula {
            val terms = ArrayList<FormulaTerm>().apply {
                if (c.ambientOn) add(FormulaTerm(TermKind.AMBIENT, c.ka))
                if (c.diffuseOn) add(FormulaTerm(TermKind.DIFFUSE, c.kd))
                if (c.specularOn) add(FormulaTerm(TermKind.SPECULAR, c.ks, c.shininess))
            }
            val lit = c.diffuseOn || c.specularOn
            // Each option as drawn: the one rule of when it matters (several lights put the ambient term outside).
            val outside = ModelOption.AMBIENT.drawn(c, lights) == AmbientPlacement.OUTSIDE_F
            val dimmed = c.attenuationOn && c.kq > 0f && (lit || (c.ambientOn && !outside))
            val definitions = ArrayList<FormulaDefinition>().apply {
                if (dimmed) add(FormulaDefinition.Attenuation(c.kq))
                val usesC = lit || (c.ambientOn && c.ambientFollowsLight)
                if (usesC && (c.intensity != 1f || c.lightColor != LightingControls.WHITE)) {
                    add(FormulaDefinition.Light(c.intensity, c.lightColor))
                }
                if (c.ambientOn && c.ambientFollowsLight) add(FormulaDefinition.AmbientIsLight)
                if (c.ambientOn || c.diffuseOn) c.surfaceColor?.let { add(FormulaDefinition.Surface(it)) }
            }
            val ambientOutside = dimmed && outside && c.ambientOn
            val summed = if (lit) lights else 1
            return LightingFormula(terms, dimmed, definitions, ambientOutside, stated(c, terms, lights), summed)
        }

        /** The options' values whose part the formula states: as drawn, none without a term (black at any). */
        private fun stated(c: LightingControls, terms: List<FormulaTerm>, lights: Int): ModelChoices {
            if (terms.isEmpty()) return ModelChoices.DEFAULT
            val drawn = c.options.map { o, v -> o.drawnValue(v, c.diffuseOn, c.specularOn, c.attenuationOn, lights) }
            return drawn.map { o, v -> if (o.note(drawn) == null) o.values[0] else v }
        }
    }
}

/** The three terms of the Phong model and the factors each multiplies its coefficient by. */
public enum class TermKind {
    /** Ka·Ca·Cp */
    AMBIENT,

    /** Kd·cosθ·C·Cp */
    DIFFUSE,

    /** Ks·cosᵖα·C: the highlight has the light's colour, not the surface's. */
    SPECULAR
}

/**
 * One term of the sum: its [coefficient] (Ka, Kd or Ks; null: the symbol) and, for [TermKind.SPECULAR], the
 * [exponent] p (null: the symbol p).
 */
public data class FormulaTerm(val kind: TermKind, val coefficient: Float?, val exponent: Float? = null)

/** What a symbol of the formula stands for, stated after it. */
public sealed interface FormulaDefinition {
    /** F(D) = 1/(1 + kq·D²); [kq] null: the symbol kq. */
    public data class Attenuation(val kq: Float?) : FormulaDefinition

    /** C = I·colour: the light's [intensity] times its [color] (channels 0-1). */
    public data class Light(val intensity: Float, val color: Vector3fc) : FormulaDefinition

    /** Ca = C: the ambient light is the light's own and fades with it (Nine Cubes). */
    public data object AmbientIsLight : FormulaDefinition

    /** Cp = the surface colour that replaces every object's own. */
    public data class Surface(val color: Vector3fc) : FormulaDefinition
}
