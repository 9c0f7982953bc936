package ua.lab4.gles.engine.lighting

/**
 * One option of the lighting model past its terms, declared once with what every front end needs: its values
 * (each a [ShaderOption] naming its `#define`; the assignment's choice first, with none; its enum is in
 * ShaderOption.kt), `shots`' flag `--<id>`, words, help and JSON key, the preview's key, the bench's label, the app's
 * switch (labels and hint lines as resource NAMES, rows of the app's OptionStrings table), its part of the formula
 * ([notes]) and the rule of when it matters ([drawn]). The workbench, the preview, shots, bench, the saved state,
 * the hint and the report iterate [ALL]; adding an option is its declaration here, its enum in ShaderOption.kt, a
 * `#ifdef` in lighting.glsl, its case in [LightingModel], its strings in both strings.xml and the app's
 * OptionStrings, and [LightingFormula] only if it reshapes the sum (docs/ARCHITECTURE.md, "Adding a lighting option").
 */
public class ModelOption<T : ShaderOption> private constructor(
    /** The stable id: `shots --<id>`, the saved state's key, the app's key for its strings. */
    public val id: String,
    /** The values, the assignment's choice first: [LightingControls] and [LightingVariant] hold one of them. */
    public val values: List<T>,
    /** `shots`' word for each value, in [values]' order (`--ambient=inside|outside`). */
    public val words: List<String>,
    /** The key of the drawn value in `shots`' JSON. */
    public val jsonKey: String,
    /** `shots --help`'s description of the flag. */
    public val help: String,
    /** The preview's key (a letter, GLFW's key code is its ASCII code): it flips to the next value. */
    public val previewKey: Char,
    /** What the preview's key does, in its key summary. */
    public val previewSummary: String,
    /** `./lab4 bench`'s label for the switch to [values]`[1]`. */
    public val benchLabel: String,
    /** What the bench switches on with it so that it shows (the ambient placement: F(D)); default nothing. */
    public val benchControls: (LightingControls) -> LightingControls = { it },
    /** The app's switch: a check box (on = [values]`[0]`) or one radio button per value. */
    public val switch: Switch,
    /** The hint's line (a resource name) for each value while it is drawn; null: no line (the default's). */
    public val hints: List<String?>,
    /** With several lights the value they force ([forcedBy]), its switch label and hint line (resource names). */
    public val forced: Forced<T>? = null,
    /**
     * Its part of the formula for each value while it is drawn, after the formula's definitions (the hint's and the
     * report's, [FormulaWriter]); null or absent: none (the default's, or an option that reshapes the sum instead).
     */
    public val notes: List<((FormulaWriter) -> String)?> = emptyList(),
    private val matters: (diffuse: Boolean, specular: Boolean, attenuated: Boolean) -> Boolean = { _, _, _ -> true }
) {
    /** The app's switch for an option: [labels] are resource names, one for a check box or one per value. */
    public class Switch(public val checkBox: Boolean, public val labels: List<String>)

    /** The value several lights force, with the switch's [label] and the hint's [hint] then (resource names). */
    public class Forced<T>(public val value: T, public val label: String, public val hint: String)

    /** The resource names of its hint lines ([hints], the forced one). */
    public val hintNames: List<String> get() = hints.filterNotNull() + listOfNotNull(forced?.hint)

    /** Every resource name it declares: its switch's labels and its hint lines. */
    public val resourceNames: List<String> get() = switch.labels + listOfNotNull(forced?.label) + hintNames

    /** `shots`' flag. */
    public val flag: String get() = "--$id"

    /** `shots`' parameter label: the words joined by `|`. */
    public val paramLabel: String get() = words.joinToString("|")

    /** The value `shots` means by [word] (any case, trimmed); an IllegalArgumentException naming the words if none. */
    public fun parse(word: String): T = requireNotNull(words.indexOf(word.trim().lowercase()).let(values::getOrNull)) {
        "$flag wants $paramLabel, got $word"
    }

    /**
     * The value [v] draws of this option, by its terms and lights: the default where it does not matter (e.g. the
     * reflection model without a specular term), else the forced one with several lights, else its own. The one
     * rule the variant ([LightingVariant.normalized]), the CPU model, the formula and the hint follow.
     */
    @Suppress("UNCHECKED_CAST")
    public fun drawn(v: LightingVariant): T =
        drawnValue(v.options[this], v.diffuse, v.specular, v.attenuated, v.lights) as T

    /** [drawn] for a value known only as a [ShaderOption] of this option, with these terms and [lights] lights. */
    internal fun drawnValue(
        value: ShaderOption,
        diffuse: Boolean,
        specular: Boolean,
        attenuated: Boolean,
        lights: Int
    ): ShaderOption =
        when {
            !matters(diffuse, specular, attenuated) -> values[0]
            forced != null && lights > 1 -> forced.value
            else -> value
        }

    /** The value after [value] in [values], round the list: what a two-way switch flips to. */
    public fun next(value: ShaderOption): T = values[(values.indexOf(value) + 1) % values.size]

    /** The value [c] draws with [lights] lights ([drawn] of its switched-on terms). */
    @Suppress("UNCHECKED_CAST")
    public fun drawn(c: LightingControls, lights: Int): T =
        drawnValue(c.options[this], c.diffuseOn, c.specularOn, c.attenuationOn, lights) as T

    /** The part of the formula [choices]' value of this option adds (its [notes] entry), null if none. */
    public fun note(choices: ModelChoices): ((FormulaWriter) -> String)? =
        notes.getOrNull(values.indexOf(choices[this]))

    /** Whether [lights] lights force this option (its switch then shows [Forced.label], disabled). */
    public fun forcedBy(lights: Int): Boolean = forced != null && lights > 1

    override fun toString(): String = id

    public companion object {
        /** Whether F(D) dims the ambient term too (it does not with several lights). */
        public val AMBIENT: ModelOption<AmbientPlacement> = ModelOption(
            id = "ambient",
            values = AmbientPlacement.entries,
            words = listOf("inside", "outside"),
            jsonKey = "ambientPlacement",
            help = "the ambient term inside F(D) (dimmed with distance: every mode's own, the assignment's " +
                "single-source form) or outside (not dimmed: its first formula; several lights always put it outside)",
            previewKey = 'O',
            previewSummary = "O ambient in/out of F(D)",
            benchLabel = "ambient outside F(D)",
            benchControls = { it.copy(attenuationOn = true) },
            switch = Switch(checkBox = true, labels = listOf("model_ambient_inside")),
            hints = listOf(null, "hint_ambient_outside"),
            forced = Forced(AmbientPlacement.OUTSIDE_F, "model_ambient_forced", "hint_ambient_forced"),
            matters = { _, _, attenuated -> attenuated }
        )

        /** The highlight's cosine: V·R or N·H. */
        public val REFLECTION: ModelOption<ReflectionModel> = ModelOption(
            id = "reflection",
            values = ReflectionModel.entries,
            words = listOf("phong", "blinn"),
            jsonKey = "reflection",
            help = "the highlight: Phong (cos of R and V, every mode's own) or Blinn-Phong (N and H = L + V)",
            previewKey = 'B',
            previewSummary = "B Blinn-Phong",
            benchLabel = "Blinn-Phong",
            switch = Switch(checkBox = false, labels = listOf("model_phong", "model_blinn")),
            hints = listOf(null, "hint_blinn"),
            notes = listOf(null, { w ->
                val lv = w.italic("L") + w.plus + w.italic("V")
                w.upright("cos") + w.italic("α") + w.equals + w.italic("N") + w.dot + w.italic("H") + w.comma +
                    w.italic("H") + w.equals + w.fraction(lv, w.delimited(lv, "|", "|"))
            }),
            matters = { _, specular, _ -> specular }
        )

        /** Per fragment or per vertex. */
        public val SHADING: ModelOption<ShadingRate> = ModelOption(
            id = "shading",
            values = ShadingRate.entries,
            words = listOf("fragment", "vertex"),
            jsonKey = "shading",
            help = "the formula per fragment (every mode's own) or per vertex (Gouraud: the colour interpolated)",
            previewKey = 'N',
            previewSummary = "N per vertex",
            benchLabel = "per vertex",
            switch = Switch(checkBox = false, labels = listOf("model_per_fragment", "model_per_vertex")),
            hints = listOf(null, "hint_per_vertex"),
            notes = listOf(null, { w ->
                val at = { p: String -> w.sub(w.italic("C"), w.italic("res")) + w.delimited(p) }
                at(w.italic("P")) + w.equals + (1..3).joinToString(w.plus) {
                    w.sub(w.italic("w"), w.upright("$it")) + w.times + at(w.sub(w.italic("P"), w.italic("$it")))
                }
            })
        )

        /**
         * Every option, in the order of their `#define`s, the variant's name, the saved state and `shots`' JSON
         * (a new option goes at the end).
         */
        public val ALL: List<ModelOption<*>> = listOf(REFLECTION, SHADING, AMBIENT)

        /**
         * [ALL] in the order people read them (the panel, the hint, `--help`, the preview's keys): the ambient
         * option first, beside the F(D) switch it depends on.
         */
        public val SHOWN: List<ModelOption<*>> = listOf(AMBIENT) + ALL.filter { it !== AMBIENT }

        /** The option [value] is a value of. */
        public fun of(value: ShaderOption): ModelOption<*> = ALL.first { value in it.values }
    }
}
