package ua.lab4.gles.app.screen

import java.util.Locale
import ua.lab4.gles.engine.lighting.FormulaText
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.ModelOption
import ua.lab4.gles.engine.lighting.ProbeReading
import ua.lab4.gles.engine.lighting.ProbeText
import ua.lab4.gles.engine.render.RenderFailure
import ua.lab4.gles.engine.scene.Mode

/** Everything the hint over the scene depends on. [probe] is read only while [probeShown]. */
data class HintState(
    val mode: Mode,
    /** Why nothing can be drawn, or null. */
    val failure: RenderFailure?,
    /** The EGL config drawn with when no accepted format was found (its sizes as text), or null. */
    val oddSurface: String?,
    val controls: LightingControls,
    val probing: Boolean,
    val probeShown: Boolean,
    val probe: ProbeReading?,
    /** The stage is wider than high. */
    val landscape: Boolean,
    val panelOpen: Boolean,
    /** How many point lights the scene has (1..4). */
    val lights: Int = 1
)

/**
 * The hint's words in the user's language, as format strings (`%1$s`...): each mode's gestures, what probing does,
 * the probe's reading with one light (10 numbers) and with several ([ProbeWords]), the two failures (1 detail), the
 * odd surface (1 format) and what each model switch does when it is not the assignment's choice ([ModelWords]).
 */
data class HintWords(
    val gestures: Map<Mode, String>,
    val probing: String,
    val probeReading: String,
    val probeLights: ProbeWords,
    val shadersFailed: String,
    val glCallFailed: String,
    val oddSurface: String,
    val model: ModelWords
)

/**
 * The probe's reading with several lights: a [head] with what N and V share (the ambient term: 1 number), a line
 * per light ([light]: its number j, then θ, α, cosθ, cosᵖα, D, F(D), diffuse and specular) and their [sum] (1).
 */
data class ProbeWords(val head: String, val light: String, val sum: String)

/**
 * What the workbench's model switches do, said in the hint while the panel is open and an option draws other than
 * the assignment's choice: each hint line an engine [ModelOption] declares ([ModelOption.hints], its forced one),
 * by its resource name (the ambient term outside F(D), forced outside by several lights, Blinn-Phong, per vertex).
 */
data class ModelWords(val lines: Map<String, String>)

/**
 * The hint text as a pure function of [HintState] and [HintWords]: a failure replaces everything; otherwise the
 * formula with its numbers, then (panel open) a line for each model switch not at the assignment's choice, then the
 * probe's numbers, or what probing does, or the scene's gestures, then a note on an odd surface. In landscape with
 * the panel closed (wide lines) the formula's two parts share one line. Any thread.
 */
object HintText {
    fun of(state: HintState, words: HintWords): String {
        state.failure?.let { f ->
            val template = when (f.kind) {
                RenderFailure.Kind.SHADERS -> words.shadersFailed
                RenderFailure.Kind.GL_CALL -> words.glCallFailed
            }
            return template.format(Locale.ROOT, f.detail)
        }
        val oneLine = state.landscape && !state.panelOpen
        val formula = FormulaText.of(state.controls, state.lights).let { if (oneLine) it.replace("\n", "; ") else it }
        val lines = ArrayList<String>().apply {
            add(formula)
            if (state.panelOpen) addAll(modelLines(state, words.model))
            val probe = state.probe
            when {
                state.probeShown && probe != null -> addAll(probeText(words, probe))
                state.probing -> add(words.probing)
                else -> add(words.gestures.getValue(state.mode))
            }
            state.oddSurface?.let { add(words.oddSurface.format(Locale.ROOT, it)) }
        }
        return lines.joinToString("\n")
    }

    /**
     * One line per option, in [ModelOption.SHOWN]'s order, that draws other than the assignment's choice by the
     * engine's rule ([ModelOption.drawn]: Blinn-Phong only with a highlight, the ambient placement only with F(D));
     * an option several lights force says so.
     */
    private fun modelLines(state: HintState, words: ModelWords): List<String> = ModelOption.SHOWN.mapNotNull { o ->
        val drawn = o.values.indexOf(o.drawn(state.controls, state.lights))
        val name = if (o.forcedBy(state.lights)) o.forced?.hint else o.hints[drawn]
        name?.let { words.lines.getValue(it) }
    }

    /**
     * One light: the reading's one template. Several: N and V once (the head), L_j and R_j's terms, the sum. The
     * templates' arguments, by name: `probe_reading` θ, α, cosθ, cosᵖα, D, F(D), ambient, diffuse, specular, C;
     * `probe_reading_light` j, θ…F(D), diffuse, specular; `probe_reading_head` the ambient; `probe_reading_sum` C.
     */
    private fun probeText(words: HintWords, r: ProbeReading): List<String> {
        if (r.count == 1) {
            val f = ProbeText.fields(r.first)
            return listOf(fill(words.probeReading, f.geometry + listOf(f.ambient, f.diffuse, f.specular, f.color)))
        }
        val w = words.probeLights
        val fields = List(r.count) { ProbeText.fields(r.terms[it]) }
        return ArrayList<String>().apply {
            add(fill(w.head, listOf(fields[0].ambient)))
            for ((j, f) in fields.withIndex()) {
                add(w.light.format(Locale.ROOT, j + 1, *f.geometry.toTypedArray(), f.diffuse, f.specular))
            }
            add(fill(w.sum, listOf(ProbeText.rgb(r.color))))
        }
    }

    private fun fill(template: String, fields: List<String>): String =
        template.format(Locale.ROOT, *fields.toTypedArray())
}
