package ua.lab4.gles.desktop.report

import ua.lab4.gles.engine.scene.Mode

/**
 * The report's fixed words in one [language] ([of]): title page, headings, captions, table heads, prompts. Each text
 * is written once, with its Ukrainian and its English side by side ([pick]).
 */
class ReportTexts private constructor(val language: ReportLanguage) {
    /** The Ukrainian or the English of one text. */
    private fun <T> pick(uk: T, en: T): T = if (language == ReportLanguage.EN) en else uk

    val ministry = pick("МІНІСТЕРСТВО ОСВІТИ І НАУКИ УКРАЇНИ", "MINISTRY OF EDUCATION AND SCIENCE OF UKRAINE")
    val reportWord = pick("ЗВІТ", "REPORT")
    val reportOf = pick("про виконання лабораторної роботи № 4", "on laboratory work No. 4")
    private val disciplineFormat = pick("з дисципліни «%s»", "in the course “%s”")
    val topic = pick("на тему «Моделювання освітлення»", "“Modelling lighting”")
    val doneBy = pick("Виконав(ла):", "Done by:")
    private val groupFormat = pick("студент(ка) групи %s", "student of group %s")
    val checkedBy = pick("Перевірив(ла):", "Checked by:")
    val taskHeading = pick("1 Варіант завдання", "1 The task")
    val variantLabel = pick("Варіант", "Variant")
    val goal = pick(
        "Мета роботи: набути навичок програмування освітлення тривимірних об’єктів засобами графіки OpenGL ES.",
        "Goal: to learn to program the lighting of three-dimensional objects with OpenGL ES."
    )
    val modelsHeading = pick(
        "1.2 Моделі відбиття світла в режимах застосунку",
        "1.2 The reflection models of the app's modes"
    )
    val modelsLead = pick(
        "Кожен режим застосунку обчислює колір точки поверхні у фрагментному шейдері phong.frag за моделлю Фонга з " +
            "коефіцієнтами режиму; ті самі формули показує підказка внизу екрана.",
        "Each mode computes the colour of a surface point in the fragment shader phong.frag with Phong's model and " +
            "the mode's coefficients; the hint at the bottom of the screen shows the same formula."
    )
    val whereWord = pick("де", "where")
    val symbols = pick(
        "§C_p$ – колір поверхні, §C$ – колір джерела світла (колір × I), §C_a$ – колір фонового підсвічування, " +
            "$\\theta$ – кут між нормаллю §N$ і напрямком на джерело §L$, $\\alpha$ – кут між відбитим променем §R$ " +
            "і напрямком на камеру §V$, §D$ – відстань від точки до джерела світла.",
        "§C_p$ is the surface colour, §C$ the light's colour (colour × I), §C_a$ the ambient colour, $\\theta$ the " +
            "angle between the normal §N$ and the direction to the light §L$, $\\alpha$ the angle between the " +
            "reflected ray §R$ and the direction to the camera §V$, §D$ the distance to the light."
    )
    val sourcesHeading = pick("2 Вихідні тексти", "2 Source texts")
    val sourcesLead = pick(
        "Нижче наведено вихідні тексти в тому порядку, в якому їх розглядає завдання: шейдери, побудова сітки та " +
            "нормалей, коефіцієнти освітлення, сцени чотирьох режимів, обробка дотиків, меню та маніфест. Номери " +
            "рядків – ті самі, що у файлах проєкту.",
        "The source texts follow in the order the task discusses them: the shaders, the mesh and its normals, the " +
            "lighting coefficients, the four modes' scenes, touch handling, the menu and the manifest. Line numbers " +
            "are those of the project's files."
    )
    val listing = pick("Лістинг", "Listing")
    val figuresHeading = pick("3 Ілюстрації (знімки екрана)", "3 Illustrations (screenshots)")
    val figuresLead = pick(
        "Роботу застосунку показано на знімках екрана телефона (портретна орієнтація) в порядку завдання; під " +
            "кожним режимом – його параметри.",
        "The app at work, as phone screens in portrait, in the task's order; each mode's parameters below it."
    )
    val figure = pick("Рисунок", "Figure")
    val table = pick("Таблиця", "Table")
    val conclusionsHeading = pick("4 Висновки", "4 Conclusions")

    /** Prompts for the student's own conclusions. */
    val prompts = listOf(
        pick(
            "Що показує кожна складова моделі відбиття (фонова, дифузна, дзеркальна) на рисунках розділу 3?",
            "What does each term of the reflection model (ambient, diffuse, specular) show in section 3?"
        ),
        pick(
            "Як змінюється освітленість із відстанню D і що задає коефіцієнт kq у F(D) = 1/(1 + kq·D²)?",
            "How does the lighting change with the distance D, and what does kq set in F(D) = 1/(1 + kq·D²)?"
        ),
        pick(
            "Чому відблиск має колір світла, а не поверхні? Від чого залежить його розмір (p)?",
            "Why does the highlight have the light's colour, not the surface's? What sets its size (p)?"
        ),
        pick(
            "Що показала перевірка на пристрої (підрозділ 3.8): чи збігаються пікселі телефона з формулою, " +
                "наскільки (max |Δ|) і скільки коштує кадр на його GPU? Якщо її не виконано, виконайте " +
                "«Перевірити пристрій» на телефоні чи емуляторі.",
            "What did the check on a device (subsection 3.8) show: do the phone's pixels match the formula, " +
                "how closely (max |Δ|), and what does a frame cost on its GPU? If it was not run, run " +
                "“Check this device” on a phone or an emulator."
        ),
        pick("Що вдалося і що було складним під час виконання роботи?", "What worked, and what was hard?")
    )
    val questionsHeading = pick("5 Контрольні запитання", "5 Control questions")
    val appendixHeading = pick("Додаток А Усі вихідні тексти", "Appendix A Every source text")

    /** Each mode's name as the report writes it: its [Mode.title], in Ukrainian with a translation. */
    val modes: Map<Mode, String> = Mode.entries.associateWith { pick("${it.title} (${ukrainian(it)})", it.title) }
    val parametersOf = pick("Параметри режиму %s", "Parameters of %s")
    val lightAtEye = pick("у камері", "at the camera")
    val lightPosition = pick("Світло (x; y; z)", "Light (x; y; z)")
    val lightNotRecorded = pick("не записане зі знімком", "not recorded with the screenshot")
    val attenuationUnderLight = pick("F(D) під світлом", "F(D) under the light")
    val shot = pick("Знімок", "Shot")

    /** Added to the caption of a figure drawn by the project, not taken on a device. */
    val simulatedScreen = pick(
        " (змодельований екран, не знімок пристрою)",
        " (simulated screen, not a device screenshot)"
    )

    /** Added to the caption of the app's own report shot (a picture with its JSON). */
    val ownAppShot = pick(" (власний знімок, «Знімок для звіту»)", " (own shot, “Shot for the report”)")
    val seconds = pick("с", "s")
    val degrees = "°"

    fun discipline(name: String) = disciplineFormat.format(name)
    fun studentOfGroup(group: String) = groupFormat.format(group)

    companion object {
        /** The translation the Ukrainian report puts after a mode's name. */
        private fun ukrainian(mode: Mode): String = when (mode) {
            Mode.DIFFUSE -> "дифузне освітлення"
            Mode.SPECULAR -> "дзеркальне освітлення"
            Mode.PYRAMID -> "піраміда"
            Mode.NINE_CUBES -> "дев’ять кубів"
        }

        private val UK = ReportTexts(ReportLanguage.UK)
        private val EN = ReportTexts(ReportLanguage.EN)

        fun of(language: ReportLanguage) = if (language == ReportLanguage.EN) EN else UK
    }
}
