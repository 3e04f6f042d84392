format: dodgebench-scenario/1
name: "fm-hard-prerelease/environment_0"
provenance:
  "imported_from": "DodgeDrone scene fm-hard-prerelease/environment_0"
  "playback": "recorded (one trajectory row per 0.02 s)"
environment: none
bounds: {min: [-5, -10, 0], max: [65, 10, 10]}
start: {position: [0, 0, 1], motors: hover}
goal: {x: 60}
time_limit_s: 30
obstacles:
  - id: "Object1"
    shape: {type: sphere, radius: 0.7105838850158261}
    pose: {orientation_wxyz: [0.7158454221923114, 0.03854939519389744, -0.6937107758711941, 0.06960341296719652]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object1.csv"}
  - id: "Object2"
    shape: {type: sphere, radius: 0.6187993007035721}
    pose: {orientation_wxyz: [0.21016598765602695, -0.7894992281981472, 0.02475513933517562, -0.5761149272355237]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object2.csv"}
  - id: "Object3"
    shape: {type: sphere, radius: 0.7703054706203315}
    pose: {orientation_wxyz: [0.7142381997478129, -0.33614103677426876, 0.5840011042522708, 0.18925038348561307]}
    motion: {type: samples, ends: pingpong, rows: [[0, 34.10078753114959, -9.162476041265036, 1.3247040225787794], [0.02, 34.09854393159593, -9.24331275139509, 1.3360288843785308], [0.04, 34.09630033204227, -9.324149461525145, 1.3473537461782823], [0.06, 34.09405673248861, -9.404986171655201, 1.3586786079780337], [0.08, 34.09181313293495, -9.485822881785257, 1.3700034697777852], [0.1, 34.08956953338129, -9.566659591915311, 1.3813283315775369], [0.12, 34.08732593382763, -9.647496302045367, 1.3926531933772883], [0.14, 34.08508233427397, -9.728333012175423, 1.4039780551770398], [0.16, 34.082838734720305, -9.809169722305478, 1.4153029169767912], [0.18, 34.08059513516665, -9.890006432435532, 1.4266277787765427], [0.2, 34.07835153561299, -9.970843142565588, 1.4379526405762941]]}
  - id: "Object4"
    shape: {type: sphere, radius: 0.5937248451173345}
    pose: {orientation_wxyz: [0.6313296770051451, 0.35921571123129037, 0.6227625596698732, -0.2907811995480538]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object4.csv"}
  - id: "Object5"
    shape: {type: sphere, radius: 0.6632004324975167}
    pose: {orientation_wxyz: [0.622645096998368, 0.407660101571087, -0.3901313112438818, 0.5421474751007084]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object5.csv"}
  - id: "Object6"
    shape: {type: sphere, radius: 0.6021827848760861}
    pose: {orientation_wxyz: [0.423481940336271, -0.6664514858004278, -0.6041113312628001, -0.10749401249984403]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object6.csv"}
  - id: "Object7"
    shape: {type: sphere, radius: 0.5642091353364677}
    pose: {orientation_wxyz: [0.5058948671987933, 0.7292048361108856, -0.4422128473857029, 0.1295318028186173]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object7.csv"}
  - id: "Object8"
    shape: {type: sphere, radius: 0.414080945050344}
    pose: {orientation_wxyz: [0.267661995280939, -0.8159974867767241, -0.4415019396015981, -0.2599638343776366]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object8.csv"}
  - id: "Object9"
    shape: {type: sphere, radius: 0.8896874906093108}
    pose: {orientation_wxyz: [0.025995435900978317, 0.5520875725199073, -0.815498239360246, -0.17171537840779783]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object9.csv"}
  - id: "Object10"
    shape: {type: sphere, radius: 0.3995999289448664}
    pose: {orientation_wxyz: [0.8149026289674878, 0.5110112674286764, 0.03757793904573026, 0.27090420513511815]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object10.csv"}
  - id: "Object11"
    shape: {type: sphere, radius: 0.9508166939053244}
    pose: {orientation_wxyz: [-0.03133559354874127, 0.6973234136166542, 0.05186079042521205, 0.7141908679165796]}
    motion: {type: samples, ends: pingpong, rows: [[0, 42.63568174054637, 9.124801340259433, 6.928337458349003], [0.02, 42.58153674867209, 9.201318095295298, 6.953928882675646], [0.04, 42.52739175679781, 9.27783485033116, 6.979520307002288], [0.06, 42.47324676492354, 9.354351605367023, 7.005111731328932], [0.08, 42.41910177304926, 9.430868360402886, 7.030703155655575], [0.1, 42.36495678117499, 9.507385115438751, 7.056294579982217], [0.12, 42.310811789300715, 9.583901870474614, 7.08188600430886], [0.14, 42.25666679742643, 9.660418625510477, 7.1074774286355025], [0.16, 42.20252180555216, 9.736935380546342, 7.133068852962145], [0.18, 42.148376813677885, 9.813452135582205, 7.158660277288789], [0.2, 42.09423182180361, 9.889968890618068, 7.184251701615431], [0.22, 42.040086829929336, 9.96648564565393, 7.209843125942074]]}
  - id: "Object12"
    shape: {type: sphere, radius: 0.9350872765120034}
    pose: {orientation_wxyz: [0.27795727156186123, -0.23896737813856034, 0.3274173881286824, 0.870880130283416]}
    motion: {type: samples, ends: pingpong, rows: [[0, 26.23446148014996, -9.958741720006696, 7.016837083573165]]}
  - id: "Object13"
    shape: {type: sphere, radius: 0.9871373238838311}
    pose: {orientation_wxyz: [-0.384372493307306, 0.5874591973655081, 0.39842597454366446, 0.5902594519601778]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object13.csv"}
  - id: "Object14"
    shape: {type: sphere, radius: 0.3360961805969235}
    pose: {orientation_wxyz: [0.5060343384973085, 0.6356550207813005, -0.058590822549542176, 0.5800336699969096]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object14.csv"}
  - id: "Object15"
    shape: {type: sphere, radius: 0.968462437930048}
    pose: {orientation_wxyz: [0.5640047959073353, 0.4441128519963874, 0.556952960884207, -0.4176909913410568]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object15.csv"}
  - id: "Object16"
    shape: {type: sphere, radius: 0.8783774408423319}
    pose: {orientation_wxyz: [0.7114937108556191, -0.660549068962052, 0.10958441587434803, -0.2131733630258359]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object16.csv"}
  - id: "Object17"
    shape: {type: sphere, radius: 0.6524904096344737}
    pose: {orientation_wxyz: [0.5467227422347009, 0.26482458713188234, -0.37430911213535834, 0.7006103551520179]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object17.csv"}
  - id: "Object18"
    shape: {type: sphere, radius: 0.5272558103331484}
    pose: {orientation_wxyz: [0.3032827871654888, -0.8671349481630956, -0.24019516898413729, 0.31369222731843416]}
    motion: {type: samples, ends: pingpong, rows: [[0, 34.610621762433034, -9.838950867169041, 4.78101739455218], [0.02, 34.6675354303367, -9.879426872587153, 4.769390276502689], [0.04, 34.72444909824037, -9.919902878005265, 4.757763158453197], [0.06, 34.781362766144035, -9.960378883423378, 4.746136040403706]]}
  - id: "Object19"
    shape: {type: sphere, radius: 0.27973827508737603}
    pose: {orientation_wxyz: [-0.4461904356401119, -0.29506947807481704, -0.7463079576687112, 0.3960713705537167]}
    motion: {type: samples, ends: pingpong, rows: [[0, 50.164486544790506, -9.58179431661972, 2.1894564421886407], [0.02, 50.207109244669844, -9.677333121099789, 2.1859154352978525], [0.04, 50.24973194454919, -9.772871925579858, 2.1823744284070647], [0.06, 50.29235464442853, -9.868410730059928, 2.1788334215162766], [0.08, 50.334977344307866, -9.963949534539998, 2.1752924146254884]]}
  - id: "Object20"
    shape: {type: sphere, radius: 0.6085415658017259}
    pose: {orientation_wxyz: [0.4983612369120499, -0.5279714032148155, 0.43953687198774805, 0.5288568928302783]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object20.csv"}
  - id: "Object21"
    shape: {type: sphere, radius: 0.8802122961579395}
    pose: {orientation_wxyz: [0.8205854578290699, 0.3437489174492271, -0.18678737217483782, -0.41663733119820046]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object21.csv"}
  - id: "Object22"
    shape: {type: sphere, radius: 0.792018402202519}
    pose: {orientation_wxyz: [0.7582983748800034, -0.10006730766900163, -0.5915840623861274, 0.25494784902201023]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object22.csv"}
  - id: "Object23"
    shape: {type: sphere, radius: 0.5079487244945525}
    pose: {orientation_wxyz: [-0.18730684925301633, -0.6784191458463716, -0.19205107746464437, 0.6839444351821692]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object23.csv"}
  - id: "Object24"
    shape: {type: sphere, radius: 0.40158744639624255}
    pose: {orientation_wxyz: [-0.2706255356807278, 0.602167244018462, 0.44980502842606074, 0.6015246180094045]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object24.csv"}
  - id: "Object25"
    shape: {type: sphere, radius: 0.3067821017785747}
    pose: {orientation_wxyz: [-0.4633639307814995, -0.37968802333648377, -0.6467910561904016, 0.4720086887099181]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object25.csv"}
  - id: "Object26"
    shape: {type: sphere, radius: 0.7606993930680442}
    pose: {orientation_wxyz: [0.24179837948183938, 0.6856428615199452, -0.6249927906382349, -0.2842734981965942]}
    motion: {type: samples, ends: pingpong, rows: [[0, 20.869501282280392, 9.452805782893456, 9.928476800742999], [0.02, 20.78147694504161, 9.400276539851255, 9.905239272413082], [0.04, 20.693452607802833, 9.347747296809052, 9.882001744083167], [0.06, 20.60542827056405, 9.29521805376685, 9.85876421575325], [0.08, 20.517403933325273, 9.24268881072465, 9.835526687423334], [0.1, 20.429379596086495, 9.190159567682448, 9.812289159093417], [0.12, 20.341355258847713, 9.137630324640247, 9.7890516307635], [0.14, 20.253330921608935, 9.085101081598044, 9.765814102433586], [0.16, 20.165306584370153, 9.032571838555842, 9.74257657410367], [0.18, 20.077282247131375, 8.980042595513641, 9.719339045773753]]}
  - id: "Object27"
    shape: {type: sphere, radius: 0.36125474999767837}
    pose: {orientation_wxyz: [-0.44516846386814235, -0.14256259535662894, -0.8549097236295202, 0.22501179885987693]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object27.csv"}
  - id: "Object28"
    shape: {type: sphere, radius: 0.8682612699305066}
    pose: {orientation_wxyz: [0.23308476982932116, -0.3538807024620607, 0.9055383376506957, -0.02098231501492437]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object28.csv"}
  - id: "Object29"
    shape: {type: sphere, radius: 0.739465466479402}
    pose: {orientation_wxyz: [0.21503923326113827, -0.7080205209385697, 0.09332403917821258, 0.6661499033999789]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object29.csv"}
  - id: "Object30"
    shape: {type: sphere, radius: 0.6716182739621367}
    pose: {orientation_wxyz: [0.22764359838572962, 0.91892048373709, 0.23971934635002695, 0.2151700993816404]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object30.csv"}
  - id: "Object31"
    shape: {type: sphere, radius: 0.7765673049254803}
    pose: {orientation_wxyz: [0.17589727878056916, 0.4234247173273759, -0.6987323624689226, -0.5491308967017069]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object31.csv"}
  - id: "Object32"
    shape: {type: sphere, radius: 0.41745907507959}
    pose: {orientation_wxyz: [0.5025635288124958, 0.6617247182279912, 0.5356132548504429, -0.15056140947179072]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object32.csv"}
  - id: "Object33"
    shape: {type: sphere, radius: 0.394576021895855}
    pose: {orientation_wxyz: [0.41239084948379445, -0.5723775108545258, 0.3096232724624548, 0.6375352550876321]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object33.csv"}
  - id: "Object34"
    shape: {type: sphere, radius: 0.783970542736399}
    pose: {orientation_wxyz: [0.7685638514842194, 0.21734751465566238, 0.5964088375926585, -0.07978823538670024]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object34.csv"}
  - id: "Object35"
    shape: {type: sphere, radius: 0.2726111702298734}
    pose: {orientation_wxyz: [0.7510415199282626, 0.03357875124594034, 0.5060370199342283, 0.4227713770641217]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object35.csv"}
  - id: "Object36"
    shape: {type: sphere, radius: 0.5412908802917118}
    pose: {orientation_wxyz: [0.11844995199439953, -0.9680228102650006, 0.21799784286495907, -0.037126650608423226]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object36.csv"}
  - id: "Object37"
    shape: {type: sphere, radius: 0.3899771649376693}
    pose: {orientation_wxyz: [0.24788095255163795, 0.8391269529504939, -0.4639031328861135, -0.13861772430883815]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object37.csv"}
  - id: "Object38"
    shape: {type: sphere, radius: 0.7298291245595829}
    pose: {orientation_wxyz: [-0.07938095558615052, -0.6875815130122589, 0.5621346313559457, -0.45269745204089384]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object38.csv"}
  - id: "Object39"
    shape: {type: sphere, radius: 0.266023926243222}
    pose: {orientation_wxyz: [0.7122162351880419, 0.419945367070221, 0.15878102270687489, 0.5396132965735629]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object39.csv"}
  - id: "Object40"
    shape: {type: sphere, radius: 0.8937367773879676}
    pose: {orientation_wxyz: [0.6585892482215635, 0.7380095058898082, 0.06988201243105835, -0.12930071802516194]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object40.csv"}
  - id: "Object41"
    shape: {type: sphere, radius: 0.6169871977052244}
    pose: {orientation_wxyz: [0.49541292826672767, -0.6544061148721132, -0.5678190843369303, -0.062451219259058]}
    motion: {type: samples, ends: pingpong, rows: [[0, 21.07250691224871, -9.934072192544631, 1.2829661784162343], [0.02, 21.15632758408126, -9.953752042816225, 1.244296444877102], [0.04, 21.240148255913812, -9.973431893087819, 1.2056267113379695], [0.06, 21.323968927746364, -9.993111743359412, 1.1669569777988373]]}
  - id: "Object42"
    shape: {type: sphere, radius: 0.8986006909134322}
    pose: {orientation_wxyz: [0.6519975221630262, 0.7105279727643934, -0.2507500079295173, 0.08469748836856116]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object42.csv"}
  - id: "Object43"
    shape: {type: sphere, radius: 0.7804330233415054}
    pose: {orientation_wxyz: [0.24557432007872687, 0.1133034019564749, 0.4660215997144349, 0.8424247509555731]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object43.csv"}
  - id: "Object44"
    shape: {type: sphere, radius: 0.30742573782844435}
    pose: {orientation_wxyz: [0.6995096117397349, 0.49626159332284336, -0.3233303508617167, 0.3998352389272828]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object44.csv"}
  - id: "Object45"
    shape: {type: sphere, radius: 0.7378460837828016}
    pose: {orientation_wxyz: [0.7950706138451379, 0.12432708930686887, -0.5908922435695928, 0.05702499762113605]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object45.csv"}
  - id: "Object46"
    shape: {type: sphere, radius: 0.32091540322695195}
    pose: {orientation_wxyz: [0.7720833866820018, -0.2749125132418706, 0.4993620072941902, -0.2809767601489594]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object46.csv"}
  - id: "Object47"
    shape: {type: sphere, radius: 0.9456707150765243}
    pose: {orientation_wxyz: [0.45411242296096854, -0.5928936724311973, -0.3865807749335701, -0.5411231883363775]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object47.csv"}
  - id: "Object48"
    shape: {type: sphere, radius: 0.651457364271417}
    pose: {orientation_wxyz: [0.6896221283657316, -0.3917187974164086, -0.544869589748203, -0.27220366269869667]}
    motion: {type: samples, ends: pingpong, rows: [[0, 43.8754314443526, -9.680306122732498, 3.3888241917029105], [0.02, 43.814378228300995, -9.725802634028152, 3.393915577327043], [0.04, 43.7533250122494, -9.771299145323805, 3.3990069629511748], [0.06, 43.692271796197794, -9.816795656619458, 3.404098348575307], [0.08, 43.6312185801462, -9.862292167915111, 3.409189734199439], [0.1, 43.57016536409459, -9.907788679210764, 3.4142811198235714], [0.12, 43.509112148042995, -9.953285190506419, 3.4193725054477033], [0.14, 43.44805893199139, -9.998781701802072, 3.4244638910718357]]}
  - id: "Object49"
    shape: {type: sphere, radius: 0.869978641209717}
    pose: {orientation_wxyz: [0.03705738803145183, -0.22818370715325945, -0.9728785433169496, 0.008141605220863239]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object49.csv"}
  - id: "Object50"
    shape: {type: sphere, radius: 0.4238540896019991}
    pose: {orientation_wxyz: [0.2455109253087846, -0.5112709059748913, -0.6483063757604257, 0.5079618975927427]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object50.csv"}
  - id: "Object51"
    shape: {type: sphere, radius: 0.9177455191585391}
    pose: {orientation_wxyz: [-0.05665082507993072, 0.1016537995981609, -0.8223743557974054, -0.5569179544347824]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object51.csv"}
  - id: "Object52"
    shape: {type: sphere, radius: 0.607502375876121}
    pose: {orientation_wxyz: [0.4266917379512617, 0.195312315380543, 0.7048812772706937, -0.5319113132638356]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object52.csv"}
  - id: "Object53"
    shape: {type: sphere, radius: 0.5525442030571679}
    pose: {orientation_wxyz: [0.6901685713751456, 0.3857090411046457, -0.5077189255030812, 0.34222415370941023]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object53.csv"}
  - id: "Object54"
    shape: {type: sphere, radius: 0.571349284193421}
    pose: {orientation_wxyz: [0.5702725697019607, 0.39287180199473054, -0.2872224028329985, 0.6617735524737857]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object54.csv"}
  - id: "Object55"
    shape: {type: sphere, radius: 0.29125528064993544}
    pose: {orientation_wxyz: [0.4430949938730686, -0.3508005729349903, -0.3654152643474999, -0.7396468542588109]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object55.csv"}
  - id: "Object56"
    shape: {type: sphere, radius: 0.45658045971018035}
    pose: {orientation_wxyz: [0.6832622618287649, 0.12107890241281016, 0.7071872772220161, -0.13556819644172077]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object56.csv"}
  - id: "Object57"
    shape: {type: sphere, radius: 0.6318467664706491}
    pose: {orientation_wxyz: [0.6404881914957083, -0.6470927075339024, -0.2676121771804063, 0.3153246375337059]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object57.csv"}
  - id: "Object58"
    shape: {type: sphere, radius: 0.9988257727588946}
    pose: {orientation_wxyz: [-0.41331128353359203, -0.41167710844917504, 0.5820594166519738, -0.5664826358940799]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object58.csv"}
  - id: "Object59"
    shape: {type: sphere, radius: 0.471037493566282}
    pose: {orientation_wxyz: [0.7896870015632873, 0.591793300694035, -0.011405955877610632, -0.16138473591440394]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object59.csv"}
  - id: "Object60"
    shape: {type: sphere, radius: 0.9709762451495725}
    pose: {orientation_wxyz: [-0.0943676961506921, -0.7326900137240921, -0.4171009899770154, 0.5294212367032454]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object60.csv"}
  - id: "Object61"
    shape: {type: sphere, radius: 0.8016977176209983}
    pose: {orientation_wxyz: [0.7408995071036335, -0.10755072030778062, 0.28927351533583223, -0.5965078341984459]}
    motion: {type: samples, ends: pingpong, rows: [[0, 57.69833499460507, -9.318937371837482, 0.38516040960808523], [0.02, 57.614447754761684, -9.384742048003341, 0.3461630504446723], [0.04, 57.5305605149183, -9.4505467241692, 0.3071656912812594], [0.06, 57.44667327507491, -9.51635140033506, 0.2681683321178465], [0.08, 57.36278603523152, -9.582156076500919, 0.22917097295443364], [0.1, 57.27889879538814, -9.647960752666778, 0.19017361379102077], [0.12, 57.19501155554475, -9.713765428832637, 0.15117625462760786], [0.14, 57.11112431570137, -9.779570104998497, 0.11217889546419496], [0.16, 57.02723707585798, -9.845374781164356, 0.07318153630078211], [0.18, 56.94334983601459, -9.911179457330217, 0.034184177137369154]]}
  - id: "Object62"
    shape: {type: sphere, radius: 0.6712073050965268}
    pose: {orientation_wxyz: [-0.1724732212248364, 0.5579466276503067, -0.4068943141174946, -0.7024140985151368]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object62.csv"}
  - id: "Object63"
    shape: {type: sphere, radius: 0.29105936632487894}
    pose: {orientation_wxyz: [0.6317667059710348, 0.22504629283349054, -0.06625591451541218, 0.738806570829021]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object63.csv"}
  - id: "Object64"
    shape: {type: sphere, radius: 0.8131958764385054}
    pose: {orientation_wxyz: [0.7298718486655501, -0.09484203536248817, -0.6485636894949676, -0.19405466632500232]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object64.csv"}
  - id: "Object65"
    shape: {type: sphere, radius: 0.9965003073144638}
    pose: {orientation_wxyz: [0.7746596452966371, -0.2852649794672091, 0.5643804167863373, -0.0010346915199095363]}
    motion: {type: samples, ends: pingpong, rows: [[0, 46.458535004295406, -9.985095463884262, 4.775066705388645]]}
  - id: "Object66"
    shape: {type: sphere, radius: 0.8236563961750225}
    pose: {orientation_wxyz: [0.07617919544519525, 0.6907644917719056, -0.044793059410794644, -0.7176592010955094]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object66.csv"}
  - id: "Object67"
    shape: {type: sphere, radius: 0.41494184598064554}
    pose: {orientation_wxyz: [0.28578865438914863, -0.5318777194217963, 0.3600498169677239, 0.7111927065898643]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object67.csv"}
  - id: "Object68"
    shape: {type: sphere, radius: 0.7386792206250522}
    pose: {orientation_wxyz: [0.8436404958476698, 0.4762394496635261, 0.24634129885072564, 0.02797614752994776]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object68.csv"}
  - id: "Object69"
    shape: {type: sphere, radius: 0.8507066675761517}
    pose: {orientation_wxyz: [-0.18077753866080312, 0.5831954034830112, -0.3901332848128892, -0.689201438588991]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object69.csv"}
  - id: "Object70"
    shape: {type: sphere, radius: 0.7755048153619124}
    pose: {orientation_wxyz: [-0.5353129666875632, 0.389200140961192, 0.6200800540906387, 0.42126476768286547]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object70.csv"}
  - id: "Object71"
    shape: {type: sphere, radius: 0.4088561984206354}
    pose: {orientation_wxyz: [0.662518108752594, -0.4668855855510967, 0.5757181081820233, 0.10787152307633296]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object71.csv"}
  - id: "Object72"
    shape: {type: sphere, radius: 0.28391680138147385}
    pose: {orientation_wxyz: [0.22241319193583464, -0.4951012206266446, -0.259687747851555, 0.7987298836294454]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object72.csv"}
  - id: "Object73"
    shape: {type: sphere, radius: 0.9886511936758489}
    pose: {orientation_wxyz: [0.7717645904543804, 0.2542473483419493, -0.3346883107948109, 0.47720167371792216]}
    motion: {type: samples, ends: pingpong, rows: [[0, 50.9218266611198, -5.933938258329724, 9.98311080576382]]}
  - id: "Object74"
    shape: {type: sphere, radius: 0.80731258219283}
    pose: {orientation_wxyz: [0.6374368591314271, -0.3265847658830073, -0.6331056087851731, -0.2935880267288809]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object74.csv"}
  - id: "Object75"
    shape: {type: sphere, radius: 0.6184756275098426}
    pose: {orientation_wxyz: [0.9227064104722531, 0.3437829527284582, -0.17392934130707732, -0.013219142150637499]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object75.csv"}
  - id: "Object76"
    shape: {type: sphere, radius: 0.7609072604363045}
    pose: {orientation_wxyz: [0.24797368592656654, 0.5212368476633878, -0.2544341881444747, -0.7759410052505209]}
    motion: {type: samples, ends: pingpong, rows: [[0, 54.77396212584506, 2.37121820503168, 0.19753923411785657], [0.02, 54.78490497884153, 2.3426230296541743, 0.1677482648659154], [0.04, 54.795847831838, 2.3140278542766692, 0.13795729561397424], [0.06, 54.80679068483447, 2.2854326788991637, 0.10816632636203312], [0.08, 54.81773353783094, 2.2568375035216586, 0.078375357110092], [0.1, 54.82867639082741, 2.228242328144153, 0.04858438785815086], [0.12, 54.83961924382388, 2.199647152766648, 0.018793418606209727]]}
  - id: "Object77"
    shape: {type: sphere, radius: 0.41930756249176926}
    pose: {orientation_wxyz: [0.39585811025949813, -0.15434293132758325, -0.44821200091737406, -0.7864989626977469]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object77.csv"}
  - id: "Object78"
    shape: {type: sphere, radius: 0.8432945445988005}
    pose: {orientation_wxyz: [-0.019707957032247758, -0.18566908477533683, 0.7267952501050267, -0.6609896003819391]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object78.csv"}
  - id: "Object79"
    shape: {type: sphere, radius: 0.5734530719980717}
    pose: {orientation_wxyz: [0.515992175913335, -0.5810408291711033, -0.15645644568694791, -0.609643346420992]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object79.csv"}
  - id: "Object80"
    shape: {type: sphere, radius: 0.3210011092943329}
    pose: {orientation_wxyz: [0.14061316999024778, -0.8350941145049389, 0.4870137242074265, 0.21368993607121184]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object80.csv"}
  - id: "Object81"
    shape: {type: sphere, radius: 0.9643331416168612}
    pose: {orientation_wxyz: [0.1809209339963229, -0.5270015463132401, -0.06758514872719217, -0.8276286809293618]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object81.csv"}
  - id: "Object82"
    shape: {type: sphere, radius: 0.25807223508777666}
    pose: {orientation_wxyz: [0.6216568208098887, -0.5262817658848765, 0.413333485112257, -0.40709425213652173]}
    motion: {type: samples, ends: pingpong, rows: [[0, 46.70119836277887, -5.000398741678672, 9.627805843366913], [0.02, 46.780887104298095, -4.983651462761193, 9.654599409085455], [0.04, 46.86057584581733, -4.966904183843713, 9.681392974803996], [0.06, 46.94026458733656, -4.950156904926234, 9.708186540522536], [0.08, 47.01995332885579, -4.933409626008755, 9.734980106241078], [0.1, 47.09964207037502, -4.916662347091276, 9.76177367195962], [0.12, 47.17933081189425, -4.899915068173796, 9.788567237678162], [0.14, 47.25901955341348, -4.8831677892563174, 9.815360803396704], [0.16, 47.338708294932715, -4.8664205103388385, 9.842154369115246], [0.18, 47.41839703645195, -4.8496732314213595, 9.868947934833788], [0.2, 47.49808577797118, -4.83292595250388, 9.895741500552328], [0.22, 47.57777451949041, -4.816178673586401, 9.92253506627087], [0.24, 47.65746326100964, -4.799431394668922, 9.949328631989411], [0.26, 47.73715200252887, -4.782684115751443, 9.976122197707953]]}
  - id: "Object83"
    shape: {type: sphere, radius: 0.7258337003995784}
    pose: {orientation_wxyz: [0.9096813537012997, 0.3436610891971665, 0.1589901979629217, -0.17058431185692025]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object83.csv"}
  - id: "Object84"
    shape: {type: sphere, radius: 0.33418642582727937}
    pose: {orientation_wxyz: [0.7078199299882821, 0.3224653395068986, -0.5549154796426367, 0.2950861941553122]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object84.csv"}
  - id: "Object85"
    shape: {type: sphere, radius: 0.37741936155221234}
    pose: {orientation_wxyz: [0.4410283495590236, 0.5509473258244552, -0.6574792526682017, 0.26395467672119066]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object85.csv"}
  - id: "Object86"
    shape: {type: sphere, radius: 0.6701638533303294}
    pose: {orientation_wxyz: [0.6096260005748483, -0.3525203447938458, -0.6335488408070101, -0.3204706105739443]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object86.csv"}
  - id: "Object87"
    shape: {type: sphere, radius: 0.45142668478981063}
    pose: {orientation_wxyz: [0.606123554927371, -0.708004457712596, -0.34793537460274215, -0.10141449167327438]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object87.csv"}
  - id: "Object88"
    shape: {type: sphere, radius: 0.554706121686748}
    pose: {orientation_wxyz: [0.2371368734585449, -0.9362073596618865, 0.12201386378640394, -0.22889844911038223]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object88.csv"}
  - id: "Object89"
    shape: {type: sphere, radius: 0.2560232556258172}
    pose: {orientation_wxyz: [0.49551346101716903, -0.5702104123146085, -0.6115327845486548, 0.23527462477062722]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object89.csv"}
  - id: "Object90"
    shape: {type: sphere, radius: 0.45713945776116166}
    pose: {orientation_wxyz: [0.40894276069184154, -0.5853819647854428, 0.361621258558482, 0.5994362677885359]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object90.csv"}
  - id: "Object91"
    shape: {type: sphere, radius: 0.5911812772007718}
    pose: {orientation_wxyz: [0.6481736029622034, 0.4171570458457986, 0.32632234214190603, -0.5471423110519082]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object91.csv"}
  - id: "Object92"
    shape: {type: sphere, radius: 0.48900035186535423}
    pose: {orientation_wxyz: [0.36544631162767893, -0.7899508152930078, 0.33675430645627025, 0.3591980509674212]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object92.csv"}
  - id: "Object93"
    shape: {type: sphere, radius: 0.25651523367972034}
    pose: {orientation_wxyz: [-0.3008116088337182, 0.336990159954217, 0.7724203231099973, 0.44644916007486074]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object93.csv"}
  - id: "Object94"
    shape: {type: sphere, radius: 0.6000961861514416}
    pose: {orientation_wxyz: [0.5140008625506429, 0.4064009314252117, 0.12304968644106595, 0.7453188384179423]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object94.csv"}
  - id: "Object95"
    shape: {type: sphere, radius: 0.5372410347542673}
    pose: {orientation_wxyz: [0.8585582035858081, -0.384940360846583, -0.20721939138978335, -0.26787843040987885]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object95.csv"}
  - id: "Object96"
    shape: {type: sphere, radius: 0.2760300196857341}
    pose: {orientation_wxyz: [0.2979206740986615, -0.825707434213901, 0.4395872015380906, -0.19029870538814858]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object96.csv"}
  - id: "Object97"
    shape: {type: sphere, radius: 0.34344423652542827}
    pose: {orientation_wxyz: [0.24083682022643838, 0.6017192632703299, 0.04062143544097779, 0.7604481923282769]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object97.csv"}
  - id: "Object98"
    shape: {type: sphere, radius: 0.30867709586050723}
    pose: {orientation_wxyz: [0.059694185732606875, 0.9834201043732479, -0.06436383580977853, -0.15867828819370058]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object98.csv"}
  - id: "Object99"
    shape: {type: sphere, radius: 0.718115821505228}
    pose: {orientation_wxyz: [0.504493738427586, 0.5677979099695547, 0.34027919255608596, -0.5543479705337993]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object99.csv"}
  - id: "Object100"
    shape: {type: sphere, radius: 0.3091717256306986}
    pose: {orientation_wxyz: [0.420151553075566, 0.6505517766019914, -0.21790259134401604, 0.5939474043160263]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object100.csv"}
  - id: "Object101"
    shape: {type: sphere, radius: 0.7219849012995714}
    pose: {orientation_wxyz: [0.12796634613956148, 0.3204428671208163, 0.12516512800329482, 0.930201415769187]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object101.csv"}
  - id: "Object102"
    shape: {type: sphere, radius: 0.700882360165779}
    pose: {orientation_wxyz: [0.4020584269601416, 0.07511230838890989, -0.12496494694636062, 0.9039308184111874]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object102.csv"}
  - id: "Object103"
    shape: {type: sphere, radius: 0.7210838272721618}
    pose: {orientation_wxyz: [0.08622663282105425, 0.8135355561959106, -0.3432509294989819, -0.4614148523784628]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object103.csv"}
  - id: "Object104"
    shape: {type: sphere, radius: 0.2954636101430247}
    pose: {orientation_wxyz: [0.13566541035575408, -0.7597009424972359, -0.047870873297699346, 0.6341590919410778]}
    motion: {type: samples, ends: pingpong, rows: [[0, 59.97531101319811, -9.543552364684675, 1.2918551810143684, 0.13566541035575408, -0.7597009424972359, -0.047870873297699346, 0.6341590919410778], [0.02, 59.97301100919038, -9.567612152086948, 1.2815881327373766, 0.15248147685075833, -0.7539796581199482, -0.02142796674023084, 0.6385960511936456], [0.04, 59.97786070114266, -9.582960307802523, 1.2772449651938667, 0.16915893660014925, -0.7476639185511977, 0.005141276749878965, 0.6421506726138002], [0.06, 59.99121551270011, -9.598483782350767, 1.2732529838092033, 0.18567432520778188, -0.7407569307951862, 0.031806196357397676, 0.6448198045274393]]}
  - id: "Object105"
    shape: {type: sphere, radius: 0.5515922107126501}
    pose: {orientation_wxyz: [0.2361876102208818, -0.3351771035505685, 0.23434537060372576, 0.8814499244484638]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object105.csv"}
  - id: "Object106"
    shape: {type: sphere, radius: 0.4253543558672778}
    pose: {orientation_wxyz: [0.15397667737119045, 0.34247020763041647, -0.6584735790092965, -0.6522406652900412]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object106.csv"}
  - id: "Object107"
    shape: {type: sphere, radius: 0.5767449743633029}
    pose: {orientation_wxyz: [0.7682383628827093, -0.21375609691543354, -0.6024022738567356, 0.03506635537105568]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object107.csv"}
  - id: "Object108"
    shape: {type: sphere, radius: 0.6956927589483606}
    pose: {orientation_wxyz: [0.37611776986384754, -0.2787905602380022, 0.36056170962451506, 0.8067257900101331]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object108.csv"}
  - id: "Object109"
    shape: {type: sphere, radius: 0.44676780108763914}
    pose: {orientation_wxyz: [0.5946471125113401, 0.46817204633916243, -0.5321267719641213, 0.3795403076981033]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object109.csv"}
  - id: "Object110"
    shape: {type: sphere, radius: 0.2803677094251692}
    pose: {orientation_wxyz: [0.2544499990354869, 0.19383834657078944, -0.08161833364525356, 0.9439387379499345]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object110.csv"}
  - id: "Object111"
    shape: {type: sphere, radius: 0.4054799917711751}
    pose: {orientation_wxyz: [0.010475061681260547, 0.7566637924988577, 0.6537025264411961, 0.004815093811843415]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object111.csv"}
  - id: "Object112"
    shape: {type: sphere, radius: 0.5012021608908117}
    pose: {orientation_wxyz: [-0.1627335395344932, 0.38255044959768625, 0.5112501857792272, 0.7521942542747114]}
    motion: {type: samples, ends: pingpong, rows: [[0, 44.051032283064494, -2.987625757738652, 0.4169673672656665, -0.1627335395344932, 0.38255044959768625, 0.5112501857792272, 0.7521942542747114], [0.02, 44.02176136960124, -2.995711729871155, 0.411262035469943, -0.1571285403537635, 0.38844190048001714, 0.4977026071364643, 0.759417952518463], [0.04, 43.98354789987937, -2.99894093866483, 0.3969625254252753, -0.15138204569174316, 0.39423995104976395, 0.484036426862716, 0.7663987700332231], [0.06, 43.94054246828551, -3.003242086417956, 0.3726994635886548, -0.14549579696229448, 0.39994156708379947, 0.4702560390857746, 0.7731345120276418], [0.08, 43.89886829080548, -3.0092466959946944, 0.35101425588672747, -0.13947159799141992, 0.4055437494591121, 0.45636588164881386, 0.7796230644967258], [0.1, 43.859271371238734, -3.012819915254515, 0.31863179863155366, -0.13331131427755438, 0.4110435354172134, 0.44237043459661624, 0.7858623951253235], [0.12, 43.81141966823609, -3.004809355848936, 0.2804423804702225, -0.12701687222634833, 0.41643799981262025, 0.42827421864283827, 0.7918505541626942], [0.14, 43.76205267003895, -2.9872253913834927, 0.23201976156539705, -0.12059025836028714, 0.421724256344897, 0.41408179361887476, 0.7975856752677535], [0.16, 43.71646944902139, -2.958908640614842, 0.1830387227775041, -0.11403351850349783, 0.4268994587737517, 0.3997977569048906, 0.8030659763246158], [0.18, 43.68195609867999, -2.924303003265956, 0.13058977029231528, -0.10734875694211647, 0.4319608021166838, 0.38542674184360426, 0.8082897602280491], [0.2, 43.65444073640267, -2.880093395124533, 0.067758381701024, -0.10053813556058583, 0.43690552382869524, 0.37097341613740487, 0.813255415638481], [0.22, 43.615226896006234, -2.842355428741909, 0.01567607308060992, -0.09360387295427515, 0.4417309049635765, 0.35644248022940206, 0.8179614177061971]]}
  - id: "Object113"
    shape: {type: sphere, radius: 0.7003622740020186}
    pose: {orientation_wxyz: [0.535302893174253, -0.7451569462956119, 0.11642856566537291, 0.3803108295115677]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object113.csv"}
  - id: "Object114"
    shape: {type: sphere, radius: 0.6828432626753931}
    pose: {orientation_wxyz: [0.16714599605041622, -0.8157027167435441, 0.5425751395217214, -0.11092119668710913]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object114.csv"}
  - id: "Object115"
    shape: {type: sphere, radius: 0.35125450307070144}
    pose: {orientation_wxyz: [0.30824195081549044, 0.7143600471780442, -0.36599934712407306, -0.5106085591311563]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object115.csv"}
  - id: "Object116"
    shape: {type: sphere, radius: 0.6706072094740615}
    pose: {orientation_wxyz: [0.7766126074274824, -0.1686820297783566, -0.3867025045535421, -0.4678465600884102]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object116.csv"}
  - id: "Object117"
    shape: {type: sphere, radius: 0.4016585183330315}
    pose: {orientation_wxyz: [0.20892746838245502, -0.702608596000449, -0.14865134066495603, -0.6637719884870761]}
    motion: {type: samples, ends: pingpong, rows: [[0, 40.30501331310832, 3.7059999562255053, 4.058442379488585, 0.20892746838245502, -0.702608596000449, -0.14865134066495603, -0.6637719884870761], [0.02, 40.2927971404301, 3.7085840531365233, 4.073141966702116, 0.21199517310920818, -0.7054378674109418, -0.13871042129048636, -0.6619477931276114], [0.04, 40.288487910662774, 3.7150693853760957, 4.09131329634933, 0.21524710902790475, -0.7077285135317216, -0.12855248936656752, -0.6605023017877891], [0.06, 40.27727479833013, 3.721446642770151, 4.0989795114817715, 0.21865857546271417, -0.7094688886004155, -0.11820427893608476, -0.6594467923387815], [0.08, 40.260514736926254, 3.727652573789581, 4.103303421920342, 0.22220430025530302, -0.710648682818682, -0.10769310105316282, -0.6587912374505878], [0.1, 40.2419505295991, 3.7271615397322524, 4.096667287313895, 0.22585850455350584, -0.711258949462549, -0.09704677855525495, -0.6585442775564392], [0.12, 40.23103742953689, 3.728119492126833, 4.087512170661123, 0.22959496883417863, -0.7112921288604026, -0.08629357960000772, -0.6587131969431661], [0.14, 40.22567847148857, 3.7332448064285417, 4.070208493054089, 0.2333871000115469, -0.7107420691834399, -0.0754621501156762, -0.6593039030226973], [0.16, 40.21343758047875, 3.7379365860773914, 4.062908663872953, 0.23720799947993385, -0.7096040440004134, -0.06458144531630122, -0.6603209088328528], [0.18, 40.19658567731758, 3.7357793382659525, 4.047748978257566, 0.2410305319376496, -0.7078747665556235, -0.05368066043496034, -0.661767318808463], [0.2, 40.17713768559116, 3.738226289859854, 4.0308272209033085, 0.24482739483705038, -0.7055524007363212, -0.04278916083016959, -0.6636448178566352], [0.22, 40.157961854815625, 3.747122202320877, 4.008242885973278, 0.24857118830435668, -0.7026365687029851, -0.03193641162195521, -0.6659536637627037], [0.24, 40.128812511549135, 3.745925445365093, 3.991815184646944, 0.25223448537171206, -0.6991283551632758, -0.021151907015186322, -0.6686926829460461], [0.26, 40.10468708532301, 3.7397481129795818, 3.967683773412242, 0.2557899023632376, -0.6950303082778633, -0.010465099468525974, -0.6718592695775639], [0.28, 40.0743652491984, 3.736153947941991, 3.9334912806989504, 0.25921016927642215, -0.6903464371937524, 9.467113225974932e-05, -0.6754493880632044], [0.3, 40.03570539987962, 3.738418478837958, 3.900204608144877, 0.2624682000001419, -0.6850822062081489, 0.010498248137826405, -0.6794575788904689]]}
  - id: "Object118"
    shape: {type: sphere, radius: 0.4937638915792018}
    pose: {orientation_wxyz: [0.7030373487071224, 0.15260575248800812, 0.6924949260318407, 0.053858593098820795]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object118.csv"}
  - id: "Object119"
    shape: {type: sphere, radius: 0.5227350493459992}
    pose: {orientation_wxyz: [-0.4050652612649459, 0.5798808021969029, 0.4233210249097944, 0.5660915996807925]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object119.csv"}
  - id: "Object120"
    shape: {type: sphere, radius: 0.6808041115457346}
    pose: {orientation_wxyz: [0.6474154338311682, -0.05012726271600998, -0.716267226428886, -0.25554211769035495]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object120.csv"}
  - id: "Object121"
    shape: {type: sphere, radius: 0.31047301655450665}
    pose: {orientation_wxyz: [0.2023499264899748, 0.3572067993111901, -0.39574084396765197, 0.8214907146104132]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object121.csv"}
  - id: "Object122"
    shape: {type: sphere, radius: 0.5233211670065248}
    pose: {orientation_wxyz: [0.8914445227815101, -0.05413258974659011, 0.03759180571614074, 0.4483114784088994]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object122.csv"}
  - id: "Object123"
    shape: {type: sphere, radius: 0.7130469831315618}
    pose: {orientation_wxyz: [0.7329337636027224, 0.1818416919778028, -0.5907744297843992, -0.2841254482490372]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object123.csv"}
  - id: "Object124"
    shape: {type: sphere, radius: 0.7386603136138626}
    pose: {orientation_wxyz: [0.45828587667713, 0.06275745176207609, -0.4299132578172164, 0.7753774230912277]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object124.csv"}
  - id: "Object125"
    shape: {type: sphere, radius: 0.3599155134570695}
    pose: {orientation_wxyz: [-0.5077889124295154, 0.14981659138041156, 0.8391202374163097, 0.12483043106230375]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object125.csv"}
  - id: "Object126"
    shape: {type: sphere, radius: 0.6106762547428197}
    pose: {orientation_wxyz: [0.0743066449462576, 0.7204343727861834, 0.05577699448994161, -0.6872712447867132]}
    motion: {type: samples, ends: pingpong, rows: [[0, 53.28290007871468, -2.5530478185909034, 9.783682477008766, 0.0743066449462576, 0.7204343727861834, 0.05577699448994161, -0.6872712447867132], [0.02, 53.285088300765416, -2.5244245274464774, 9.77663667420325, 0.037995639311619894, 0.7139121780959145, 0.029576305684524407, -0.6985778235112422], [0.04, 53.287603022350766, -2.5020870235395014, 9.780364439648688, 0.0017320262045625312, 0.7057785513975093, 0.0031587342417447595, -0.7084233613246037], [0.06, 53.293653713145346, -2.4714319847023045, 9.784506365730246, -0.034400985528774936, 0.6960344544926428, -0.02339621901596184, -0.7168020837647832], [0.08, 53.29398144910048, -2.451757687563295, 9.799349068452164, -0.070320250855048, 0.6846854030932248, -0.0500089750256022, -0.7237126940489853], [0.1, 53.28693465152319, -2.4230790957657313, 9.81024920903948, -0.10594294682029085, 0.6717414581580786, -0.07660013308989386, -0.7291583675864262], [0.12, 53.27642542239409, -2.385117923458048, 9.832879072141413, -0.14118682993313125, 0.6572172023279766, -0.10309072666983123, -0.7331467316249228], [0.14, 53.25908263465774, -2.3383668221474823, 9.852973763508915, -0.17597049179770208, 0.6411317015349556, -0.12940247749737693, -0.735689830105669], [0.16, 53.24633082027546, -2.301011079752299, 9.883056102767808, -0.2102136121352312, 0.623508451912463, -0.15545804714798434, -0.7368040738511953], [0.18, 53.24185648603196, -2.2697399118026858, 9.91331313868672, -0.24383720834217074, 0.6043753121830666, -0.18118128522150878, -0.7365101762616726], [0.2, 53.24448067027964, -2.249947079949364, 9.943994888283981, -0.2767638807445367, 0.5837644217500397, -0.20649747329183477, -0.7348330747442943], [0.22, 53.25798011087559, -2.2420153919772083, 9.980901231326404, -0.3089180527228156, 0.5617121047679379, -0.23133356380019982, -0.7318018381492465]]}
  - id: "Object127"
    shape: {type: sphere, radius: 0.6308046798879773}
    pose: {orientation_wxyz: [-0.2551909395811037, 0.43357744960870026, -0.6212651830153507, -0.600764306462552]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object127.csv"}
  - id: "Object128"
    shape: {type: sphere, radius: 0.2962147102906856}
    pose: {orientation_wxyz: [0.345273851617427, -0.14076993865048232, 0.13762806147012385, -0.9176210048040433]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object128.csv"}
  - id: "Object129"
    shape: {type: sphere, radius: 0.6689812302998893}
    pose: {orientation_wxyz: [0.4545568449227333, 0.5498946154820044, -0.47150427802742223, 0.5183412991452908]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object129.csv"}
  - id: "Object130"
    shape: {type: sphere, radius: 0.4601432024642789}
    pose: {orientation_wxyz: [0.44741413954345943, 0.5264465038860654, 0.2383780599007045, 0.6825324657777834]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object130.csv"}
  - id: "Object131"
    shape: {type: sphere, radius: 0.553316423464752}
    pose: {orientation_wxyz: [-0.6419791546594303, -0.1181984802408387, 0.7469893378365672, -0.12609049690601565]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object131.csv"}
  - id: "Object132"
    shape: {type: sphere, radius: 0.39791861549979185}
    pose: {orientation_wxyz: [0.09765351124912, -0.7039715253161497, -0.5278688868692343, 0.46501862496055685]}
    motion: {type: samples, ends: pingpong, file: "dodgedrone-prerelease-hard.samples/Object132.csv"}
  - id: "static_1"
    shape: {type: sphere, radius: 1.4287042506528078}
    pose: {position: [2.8628633632612543, 8.823789133799902, 1.455250136812437], orientation_wxyz: [0.8028316336414965, 0.38114646782981826, -0.4391355175363013, -0.13171459798937954]}
    motion: {type: static}
  - id: "static_2"
    shape: {type: sphere, radius: 0.5887617875741024}
    pose: {position: [19.995225897790476, 0.39557894642148916, 9.569700754076234], orientation_wxyz: [0.30618805045003583, -0.22536051368362026, -0.5426664061319004, 0.7489824352344642]}
    motion: {type: static}
  - id: "static_3"
    shape: {type: sphere, radius: 1.1813619024290318}
    pose: {position: [11.72544986777506, -8.3285747770364, 4.29107301205479], orientation_wxyz: [0.13089479283111496, 0.7856105042790229, -0.1320181987714383, -0.5901303957341155]}
    motion: {type: static}
  - id: "static_4"
    shape: {type: sphere, radius: 1.165783339110299}
    pose: {position: [59.35570987384672, 1.5356723340387202, 3.7679691927012904], orientation_wxyz: [0.9016630046301398, -0.2777647421093885, 0.2464295018143527, -0.22163725940776072]}
    motion: {type: static}
  - id: "static_5"
    shape: {type: sphere, radius: 1.2994491405370303}
    pose: {position: [7.0745403551470805, -8.289892864167035, 4.622762325487997], orientation_wxyz: [0.770779630009239, 0.03683207717536649, -0.34380860360522447, 0.5351054140454892]}
    motion: {type: static}
  - id: "static_6"
    shape: {type: sphere, radius: 0.20402367279582856}
    pose: {position: [49.8347857165276, 0.7738476667611334, 8.469873681936587], orientation_wxyz: [0.23372382991318938, 0.09028500469591784, 0.9069194748938902, 0.33870172027310236]}
    motion: {type: static}
  - id: "static_7"
    shape: {type: sphere, radius: 1.1430648201012708}
    pose: {position: [11.295085808143153, 9.927337988424433, 6.544940516847724], orientation_wxyz: [0.8303267777497191, 0.2508051524159602, 0.31918035168438896, 0.38180901085753005]}
    motion: {type: static}
  - id: "static_8"
    shape: {type: sphere, radius: 0.40621947470583364}
    pose: {position: [8.085045271444676, 5.949289078399094, 5.9786351159522795], orientation_wxyz: [0.4991606045913001, 0.2209792879990554, 0.09925709568816977, 0.8319584569286063]}
    motion: {type: static}
  - id: "static_9"
    shape: {type: sphere, radius: 0.4839087377966186}
    pose: {position: [25.233025527988335, 7.725001467451747, 6.971111523209485], orientation_wxyz: [-0.452856128173517, -0.48005784054730377, 0.5558065082348077, -0.5055145124609002]}
    motion: {type: static}
  - id: "static_10"
    shape: {type: sphere, radius: 1.4309321809321058}
    pose: {position: [18.40160548674919, 0.7835407653363173, 9.586392388143581], orientation_wxyz: [0.04854023969049727, -0.1606944533669407, -0.5818245832870603, 0.7958022945874984]}
    motion: {type: static}
  - id: "static_11"
    shape: {type: sphere, radius: 0.13355937398640289}
    pose: {position: [39.116108711413716, 2.920998536588309, 1.0301500551627751], orientation_wxyz: [0.32338394749157706, -0.8610048662545873, 0.29981984336466, 0.25338015769881383]}
    motion: {type: static}
  - id: "static_12"
    shape: {type: sphere, radius: 0.2323578775447836}
    pose: {position: [43.041370228137104, 2.4223904364169577, 0.4805685873593002], orientation_wxyz: [0.06597817695431568, 0.6085987898461666, -0.6667640964091448, -0.4250647396612229]}
    motion: {type: static}
  - id: "static_13"
    shape: {type: sphere, radius: 0.8459283537246717}
    pose: {position: [33.05868410658976, 3.9542044245365116, 9.921857521528828], orientation_wxyz: [0.40133974860286126, -0.7616744870906212, -0.3604217536461063, 0.35899100463005573]}
    motion: {type: static}
  - id: "static_14"
    shape: {type: sphere, radius: 0.28349045765934}
    pose: {position: [11.005709457497304, 0.3015079169960977, 8.435038522397091], orientation_wxyz: [0.3301950810321975, 0.10448825711547075, 0.6110214119688704, 0.7118330188342485]}
    motion: {type: static}
  - id: "static_15"
    shape: {type: sphere, radius: 1.3933126526990476}
    pose: {position: [7.821788148829398, 8.466940243602362, 6.818479791120328], orientation_wxyz: [0.7704203980029996, 0.2401679446113438, 0.5892617826399245, -0.039272385235438134]}
    motion: {type: static}
  - id: "static_16"
    shape: {type: sphere, radius: 0.12735002329532544}
    pose: {position: [19.150744641838426, -3.6823742945443394, 4.930558700579337], orientation_wxyz: [0.6191691855802033, -0.7030335972695044, -0.14611039972542833, -0.31784435157844704]}
    motion: {type: static}
  - id: "static_17"
    shape: {type: sphere, radius: 0.4452206873550599}
    pose: {position: [38.271713115601735, -6.391019544153675, 3.012747842476453], orientation_wxyz: [0.24799197865616915, 0.15776244095200986, 0.3743144110517197, 0.8794883242124741]}
    motion: {type: static}
  - id: "static_18"
    shape: {type: sphere, radius: 0.2317225283170386}
    pose: {position: [18.014046066031383, 8.784087571680178, 4.366610942985814], orientation_wxyz: [-0.23793034052143522, 0.5774277732291201, -0.3905554243227511, -0.6763377708623775]}
    motion: {type: static}
  - id: "static_19"
    shape: {type: sphere, radius: 1.443678264925801}
    pose: {position: [57.59548886186969, -4.279426353002322, 4.625131044998037], orientation_wxyz: [0.3308758856869412, 0.6525962315687592, -0.18376833619627664, -0.6564057475561811]}
    motion: {type: static}
  - id: "static_20"
    shape: {type: sphere, radius: 0.1688672147392093}
    pose: {position: [27.83393426340553, 1.321393382093012, 9.249388504006099], orientation_wxyz: [0.7262488555540467, -0.6329716725322937, -0.15235494641754932, -0.22067494619963954]}
    motion: {type: static}
  - id: "static_21"
    shape: {type: sphere, radius: 1.2221744099213943}
    pose: {position: [56.28741139839765, -4.621158561925489, 5.771702164185165], orientation_wxyz: [0.0867772625270909, 0.3573373882130968, -0.016670840316118096, 0.9297858789939226]}
    motion: {type: static}
  - id: "static_22"
    shape: {type: sphere, radius: 0.887530006426101}
    pose: {position: [16.816022153883885, -6.2861947036726935, 7.111196525213358], orientation_wxyz: [-0.008580482695769696, -0.9723611869644135, -0.09793674861533888, 0.21177462235244418]}
    motion: {type: static}
  - id: "static_23"
    shape: {type: sphere, radius: 1.1984010580898359}
    pose: {position: [32.74863241005209, -7.375802102865833, 3.299295645053263], orientation_wxyz: [0.8949793017031679, 0.1517855856686644, 0.39264280883045566, -0.14766451902830563]}
    motion: {type: static}
  - id: "static_24"
    shape: {type: sphere, radius: 0.2546420373863096}
    pose: {position: [25.145280003653884, 1.9936038496868633, 4.396317071065891], orientation_wxyz: [-0.2488578414646697, -0.3863233688519319, 0.8732315144732727, -0.1621442307057339]}
    motion: {type: static}
  - id: "static_25"
    shape: {type: sphere, radius: 0.9967205980464983}
    pose: {position: [4.8331133630462375, 8.014055599246166, 1.0229527660822135], orientation_wxyz: [0.8302321599660977, 0.5262145814367764, 0.05087762799223648, -0.17670382511770882]}
    motion: {type: static}
  - id: "static_26"
    shape: {type: sphere, radius: 1.087676622421136}
    pose: {position: [1.5747221723154214, 9.215581034742296, 4.188305095484825], orientation_wxyz: [0.4812422739344652, -0.37885383045398086, -0.3495042572340357, -0.7090292117423769]}
    motion: {type: static}
  - id: "static_27"
    shape: {type: sphere, radius: 1.085930017570361}
    pose: {position: [48.530476478194345, -5.332175768872897, 2.0618551100463067], orientation_wxyz: [-0.014247852380349785, -0.7984941677814277, 0.08471963689691027, -0.5958411246680182]}
    motion: {type: static}
  - id: "static_28"
    shape: {type: sphere, radius: 1.3871872467277253}
    pose: {position: [45.29120496604609, 6.73918928364084, 3.8010544380583946], orientation_wxyz: [0.06600337789946212, -0.9727357583139472, 0.13166187064136933, 0.17914756605230828]}
    motion: {type: static}
  - id: "static_29"
    shape: {type: sphere, radius: 1.355385062011201}
    pose: {position: [52.37020187943414, 2.2604278001468554, 9.950130003475415], orientation_wxyz: [0.7675871675048153, 0.10474364710633724, -0.5619684915884896, 0.2898794976098784]}
    motion: {type: static}
  - id: "static_30"
    shape: {type: sphere, radius: 1.2598735459147419}
    pose: {position: [36.05041062206648, 2.2129982733108946, 6.4422249938106475], orientation_wxyz: [0.8785444745023007, 0.10273010737400962, 0.3093802461311549, 0.34912747623787327]}
    motion: {type: static}
  - id: "static_31"
    shape: {type: sphere, radius: 1.1230101751460062}
    pose: {position: [52.93428757378189, 4.664915727220942, 1.7442318066310147], orientation_wxyz: [0.6459992310645609, 0.5390374411563381, -0.5053621179801164, -0.19165792497643855]}
    motion: {type: static}
  - id: "static_32"
    shape: {type: sphere, radius: 1.4538508805333779}
    pose: {position: [38.45290017835518, 1.653975527518952, 2.676904014272253], orientation_wxyz: [0.7267954599531209, 0.25596602702831106, 0.3200597167495189, 0.5511910105517788]}
    motion: {type: static}
  - id: "static_33"
    shape: {type: sphere, radius: 0.256194094666585}
    pose: {position: [56.74292776702216, -0.7955433949481012, 3.2512948842751985], orientation_wxyz: [-0.4789863848447885, -0.30527385300607673, 0.7665899096349433, -0.299532683108261]}
    motion: {type: static}
  - id: "static_34"
    shape: {type: sphere, radius: 1.2804372503078196}
    pose: {position: [29.950102872010095, 7.208855718052071, 6.08555275542093], orientation_wxyz: [0.44438495726490385, 0.15222395165357588, -0.8293562511152426, 0.3025195647155903]}
    motion: {type: static}
  - id: "static_35"
    shape: {type: sphere, radius: 0.5606822043222675}
    pose: {position: [53.49616882294998, -0.21249556707934403, 2.2378948197139636], orientation_wxyz: [0.06827901165963934, -0.19097966561648047, 0.7078813510890427, -0.6765860896206422]}
    motion: {type: static}
  - id: "static_36"
    shape: {type: sphere, radius: 1.0167242406061878}
    pose: {position: [52.95798548942188, 7.593561394011548, 7.14736500735401], orientation_wxyz: [0.20255239345700443, -0.8671811823608995, 0.3268551389132704, 0.31644121575733114]}
    motion: {type: static}
  - id: "static_37"
    shape: {type: sphere, radius: 1.0390607589451801}
    pose: {position: [9.318383906930025, -9.304294522929585, 9.381476361666941], orientation_wxyz: [0.578391848598936, -0.6007522497791988, 0.4062030784566066, -0.37357551165984176]}
    motion: {type: static}
  - id: "static_38"
    shape: {type: sphere, radius: 0.6115483788080665}
    pose: {position: [28.738048954467367, -0.9973056079318461, 4.04438626278079], orientation_wxyz: [-0.16829471389026557, 0.6097654923040106, 0.23463213413611106, 0.7381129285567185]}
    motion: {type: static}
  - id: "static_39"
    shape: {type: sphere, radius: 0.329857458685119}
    pose: {position: [28.97890934880599, -4.302436220444365, 6.780350314229928], orientation_wxyz: [0.5885933047743221, 0.559895543395629, -0.17648581272884994, -0.5558126122768293]}
    motion: {type: static}
  - id: "static_40"
    shape: {type: sphere, radius: 0.9059326797575141}
    pose: {position: [24.362433929826224, 1.2503920675565219, 6.18987474608688], orientation_wxyz: [0.11559050244904716, -0.8991877515286598, -0.4195111128255145, 0.045941805148562345]}
    motion: {type: static}
  - id: "static_41"
    shape: {type: sphere, radius: 1.3230983315825524}
    pose: {position: [32.50020843588318, -7.5917230262358215, 2.3224228371518962], orientation_wxyz: [0.2740135401335295, 0.7582785148239859, 0.005699550324749669, 0.5915215878612683]}
    motion: {type: static}
  - id: "static_42"
    shape: {type: sphere, radius: 0.3186111030536323}
    pose: {position: [9.97546774344409, 8.920041921623998, 5.031151014759657], orientation_wxyz: [0.744372434302364, 0.5552561515825062, -0.36677395563419146, 0.055472070891628866]}
    motion: {type: static}
  - id: "static_43"
    shape: {type: sphere, radius: 0.17724178617403674}
    pose: {position: [28.37979292781131, -8.780125811607986, 7.182887389133676], orientation_wxyz: [0.5729159027549661, 0.08603639466840574, 0.34111505897873273, -0.7402740193339626]}
    motion: {type: static}
  - id: "static_44"
    shape: {type: sphere, radius: 1.0917417964648535}
    pose: {position: [15.697138205090894, -9.779651460588255, 5.338861090897131], orientation_wxyz: [-0.023845679750084586, -0.3306373829386786, 0.8710092613121804, -0.3625647132156242]}
    motion: {type: static}
  - id: "static_45"
    shape: {type: sphere, radius: 0.40364284823578184}
    pose: {position: [32.80203031968258, -8.57907501204831, 5.971624129215394], orientation_wxyz: [0.7340870232887561, -0.19681961663149702, -0.6366580816011815, 0.1305556122117591]}
    motion: {type: static}
  - id: "static_46"
    shape: {type: sphere, radius: 0.4835807521550624}
    pose: {position: [6.2190613141215145, -5.322339458873611, 6.0559216077153], orientation_wxyz: [-0.11092382526860317, 0.6998778948067674, 0.1544944530865338, 0.6884753454657041]}
    motion: {type: static}
  - id: "static_47"
    shape: {type: sphere, radius: 0.5463345728640545}
    pose: {position: [44.58010389948659, -1.5469278488111033, 6.934696576554441], orientation_wxyz: [0.6942771390394398, -0.1074558170892784, 0.146655724319445, -0.6963652777854629]}
    motion: {type: static}
  - id: "static_48"
    shape: {type: sphere, radius: 1.472722013843016}
    pose: {position: [36.43784633765797, -2.406836947917375, 3.747811758856657], orientation_wxyz: [0.7478554975063791, 0.42911695709679337, 0.46545043869035463, 0.1998166186893154]}
    motion: {type: static}
  - id: "static_49"
    shape: {type: sphere, radius: 1.3951029677055882}
    pose: {position: [12.719988639218702, 1.9185658916180355, 7.423820524067071], orientation_wxyz: [0.10784772489389785, -0.668219761727195, 0.0673507964766566, 0.7330177954773137]}
    motion: {type: static}
  - id: "static_50"
    shape: {type: sphere, radius: 1.4534428859929314}
    pose: {position: [36.5220888384209, 7.897080252874645, 6.291612455700655], orientation_wxyz: [0.5453081882644223, -0.16150993232592353, 0.1934597381530277, 0.7994540957963822]}
    motion: {type: static}
  - id: "static_51"
    shape: {type: sphere, radius: 0.8569601338967485}
    pose: {position: [52.91423040009104, 1.3983697199871, 1.6121921021930286], orientation_wxyz: [0.2251000884422966, -0.6052679703191234, 0.034343771992238786, 0.762758900055833]}
    motion: {type: static}
  - id: "static_52"
    shape: {type: sphere, radius: 1.1111143737292202}
    pose: {position: [43.11774885958806, 9.933445112482719, 1.5601744743685753], orientation_wxyz: [0.5828326347368963, -0.10281398020013047, 0.7433559444869344, -0.3117007301194412]}
    motion: {type: static}
  - id: "static_53"
    shape: {type: sphere, radius: 1.3477566375939891}
    pose: {position: [28.484759906614894, -7.15372512799693, 5.589953490641324], orientation_wxyz: [-0.2256199682492714, -0.47718322336779573, 0.48691027757724253, -0.6959239777828973]}
    motion: {type: static}
  - id: "static_54"
    shape: {type: sphere, radius: 0.9584210884923}
    pose: {position: [26.660107855214243, 1.8168124467006592, 1.598743850865183], orientation_wxyz: [0.6499070334948152, -0.28482465126951384, -0.6547100807210133, -0.26048123933491485]}
    motion: {type: static}
  - id: "static_55"
    shape: {type: sphere, radius: 0.7555517257660779}
    pose: {position: [38.210063502472295, -7.902232364586301, 3.6027640420254095], orientation_wxyz: [0.33482505804609003, 0.047628843646317726, 0.8692968938269112, -0.3604810454659595]}
    motion: {type: static}
  - id: "static_56"
    shape: {type: sphere, radius: 0.3509758111151445}
    pose: {position: [28.820352337882625, 2.6138542868444077, 5.8683644299304145], orientation_wxyz: [0.7291458309574292, -0.42813275416219637, 0.4448673582330228, 0.2951977906246317]}
    motion: {type: static}
  - id: "static_57"
    shape: {type: sphere, radius: 1.3753449896894077}
    pose: {position: [21.62218241011701, -4.579293055249374, 8.997560197241445], orientation_wxyz: [0.5872796809672713, 0.5934217074788137, -0.06519087510655724, 0.5465376503213208]}
    motion: {type: static}
  - id: "static_58"
    shape: {type: sphere, radius: 1.2568393073507478}
    pose: {position: [57.81181601373667, 2.2569480986722272, 1.8075358640805006], orientation_wxyz: [-0.4180280403349001, -0.14805378449045192, 0.8545034367797233, -0.2704746031025083]}
    motion: {type: static}
  - id: "static_59"
    shape: {type: sphere, radius: 0.6723206573958848}
    pose: {position: [5.530569142908872, -3.4286975914089375, 4.420182113981085], orientation_wxyz: [0.568041752850724, 0.28776216081813116, 0.37479313929552616, 0.6738335169435856]}
    motion: {type: static}
  - id: "static_60"
    shape: {type: sphere, radius: 0.3506110594796121}
    pose: {position: [37.768177421898564, 5.323242525699152, 8.76165185455468], orientation_wxyz: [0.5550368497402769, 0.5749503600624745, -0.4704222495040392, 0.37425804742981816]}
    motion: {type: static}
  - id: "static_61"
    shape: {type: sphere, radius: 0.7947910642550179}
    pose: {position: [39.303222852978, 7.235142514707274, 0.6157742874512384], orientation_wxyz: [0.3425121958464573, -0.6686935314873421, 0.2382962141714624, 0.6154260889456781]}
    motion: {type: static}
  - id: "static_62"
    shape: {type: sphere, radius: 1.3331061992875137}
    pose: {position: [2.997342026258172, 4.114136465772589, 6.923535832131236], orientation_wxyz: [0.10959421752477472, 0.9393798846681604, 0.324297722613368, -0.019634838266438963]}
    motion: {type: static}
  - id: "static_63"
    shape: {type: sphere, radius: 0.0840166965085136}
    pose: {position: [25.054001945743593, -2.289609327623694, 3.2368064519391835], orientation_wxyz: [0.8244663441284763, 0.34558171829548145, -0.33405040973290473, -0.2987287182991384]}
    motion: {type: static}
  - id: "static_64"
    shape: {type: sphere, radius: 0.08073244104303769}
    pose: {position: [31.413612654549755, 4.66646665149165, 0.7506962873757006], orientation_wxyz: [-0.18906329503723043, -0.5597990332277266, -0.7916142960562244, 0.15564998922703444]}
    motion: {type: static}
  - id: "static_65"
    shape: {type: sphere, radius: 0.6572591900861618}
    pose: {position: [29.564026992322884, 7.381288476112278, 3.4624222381839087], orientation_wxyz: [0.9412346118225011, -0.29885724193157864, -0.10405101380955856, -0.1180471980929599]}
    motion: {type: static}
  - id: "static_66"
    shape: {type: sphere, radius: 0.717208508432513}
    pose: {position: [12.231771291149933, -2.881286128194116, 3.9284030809400026], orientation_wxyz: [0.4392531525253134, -0.25975462018866524, 0.8418238135124242, -0.1758319433169504]}
    motion: {type: static}
  - id: "static_67"
    shape: {type: sphere, radius: 1.3460470650357836}
    pose: {position: [51.06357905479549, -5.099073290704197, 8.22208555048599], orientation_wxyz: [0.09647830458448059, 0.7504550103342811, -0.6035834751446145, -0.2513885493434989]}
    motion: {type: static}
  - id: "static_68"
    shape: {type: sphere, radius: 0.6536936668236203}
    pose: {position: [18.81837063790025, 9.787114314438139, 0.9125085469805816], orientation_wxyz: [0.009116939421108167, -0.4624745609902182, -0.3627175761986914, 0.8089932767143639]}
    motion: {type: static}
  - id: "static_69"
    shape: {type: sphere, radius: 1.1234103470183878}
    pose: {position: [3.5041697141358252, -0.594347777296381, 4.693233104100281], orientation_wxyz: [0.6087516436450338, 0.23974899585050083, -0.5730138172446987, 0.4935554888711152]}
    motion: {type: static}
  - id: "static_70"
    shape: {type: sphere, radius: 0.9034677012578612}
    pose: {position: [33.54537985752187, 6.096466728826787, 4.503560737775665], orientation_wxyz: [0.24406846905825452, 0.5064775314673204, -0.22724420738838735, 0.795154804260625]}
    motion: {type: static}
  - id: "static_71"
    shape: {type: sphere, radius: 1.0767455716256809}
    pose: {position: [19.10494254596404, -0.7049464884913821, 7.913533367920919], orientation_wxyz: [0.3324256726736455, -0.7077990656112565, 0.6199381377591852, 0.0647329917351267]}
    motion: {type: static}
  - id: "static_72"
    shape: {type: sphere, radius: 0.7699953020904904}
    pose: {position: [30.39612192697716, -5.743948987803673, 5.097828628184665], orientation_wxyz: [0.7978096739205306, -0.4706893936181416, 0.03532352791642668, 0.3751046084890723]}
    motion: {type: static}
  - id: "static_73"
    shape: {type: sphere, radius: 1.213071829532806}
    pose: {position: [37.17789171561529, 3.8880010373644875, 3.9537234007329913], orientation_wxyz: [0.7428523554245818, -0.1907197479645996, -0.6367002689755701, -0.08005700008685893]}
    motion: {type: static}
  - id: "static_74"
    shape: {type: sphere, radius: 1.136394643950734}
    pose: {position: [52.21599275212943, -3.2856241490183713, 1.5713511581696926], orientation_wxyz: [0.6982685812525704, -0.17281896760702628, 0.6811371242808437, 0.1364067842784471]}
    motion: {type: static}
  - id: "static_75"
    shape: {type: sphere, radius: 1.3257376411457826}
    pose: {position: [36.01022759469578, 4.758423041090243, 2.5220854346840014], orientation_wxyz: [0.8801717608065089, -0.05689611519512239, -0.2658904856937801, -0.38905366361467236]}
    motion: {type: static}
  - id: "static_76"
    shape: {type: sphere, radius: 1.0518526608723167}
    pose: {position: [43.6644081306754, 6.785135227426281, 1.860703930630514], orientation_wxyz: [0.3005373221506148, -0.12387056878270922, -0.47033233137577574, -0.8204394543454215]}
    motion: {type: static}
  - id: "static_77"
    shape: {type: sphere, radius: 1.3715794683670683}
    pose: {position: [41.459132985349804, -8.360318198598833, 6.260251411825486], orientation_wxyz: [0.45106779500135474, 0.7071633691445447, 0.44866038632300737, -0.3084828543002708]}
    motion: {type: static}
  - id: "static_78"
    shape: {type: sphere, radius: 1.1844298019952206}
    pose: {position: [44.474488207790245, 2.34487866920432, 9.459900019567966], orientation_wxyz: [0.02171112344223501, -0.90472309334649, -0.3119732378226722, 0.2892705487374629]}
    motion: {type: static}
  - id: "static_79"
    shape: {type: sphere, radius: 1.3472839056197283}
    pose: {position: [55.98009803022231, -1.2779280342971475, 3.283737228438458], orientation_wxyz: [0.6458348296052903, 0.3712341109137156, -0.3501771061686109, 0.5678543845724768]}
    motion: {type: static}
  - id: "static_80"
    shape: {type: sphere, radius: 0.896290877075574}
    pose: {position: [40.7790004308533, -1.862927753244339, 5.659201228680191], orientation_wxyz: [0.5924130086885107, 0.4291179533892012, 0.499216758357873, -0.464421400659301]}
    motion: {type: static}
  - id: "static_81"
    shape: {type: sphere, radius: 0.5303546856856701}
    pose: {position: [38.45136833979311, -4.865335022576804, 1.9012924249692686], orientation_wxyz: [0.2812610985753269, 0.7172438427166871, 0.2679131034540936, -0.5785119130240938]}
    motion: {type: static}
  - id: "static_82"
    shape: {type: sphere, radius: 0.606007396408826}
    pose: {position: [11.612531225291855, 0.348231670849934, 1.672178136106367], orientation_wxyz: [0.04380052113031048, -0.910053631497215, -0.4109487029826457, -0.03170277060960904]}
    motion: {type: static}
  - id: "static_83"
    shape: {type: sphere, radius: 0.8861370196599038}
    pose: {position: [34.762796985103606, -1.8104731286398952, 6.771213075803098], orientation_wxyz: [0.29703954480598477, 0.40826610674523583, 0.5017234885405291, 0.7023957829822604]}
    motion: {type: static}
  - id: "static_84"
    shape: {type: sphere, radius: 0.9748224064182185}
    pose: {position: [8.481705026672255, 5.024978435436882, 9.43630163989392], orientation_wxyz: [0.18514605098242937, 0.24349826473800787, 0.47431602407101714, -0.8255021769714802]}
    motion: {type: static}
  - id: "static_85"
    shape: {type: sphere, radius: 0.8474635443944121}
    pose: {position: [40.029928725674004, 5.1169844811782035, 2.610597015164269], orientation_wxyz: [-0.07678818021460308, 0.8295814554438258, 0.2500067847748145, 0.49335057690205764]}
    motion: {type: static}
  - id: "static_86"
    shape: {type: sphere, radius: 0.8901214113680835}
    pose: {position: [16.267436145630505, -2.9354798945788545, 0.9857815513365786], orientation_wxyz: [0.8774311227649226, 0.05040346329907132, -0.4692247436262663, -0.08603636242782108]}
    motion: {type: static}
  - id: "static_87"
    shape: {type: sphere, radius: 0.9939533847117614}
    pose: {position: [5.0499175613746505, -1.4929142838367504, 4.37518256111871], orientation_wxyz: [0.5603540916357466, 0.6826754301830904, 0.054748632277735965, 0.46578979838026396]}
    motion: {type: static}
  - id: "static_88"
    shape: {type: sphere, radius: 0.9994868592142432}
    pose: {position: [26.81046834717005, 3.9385820741596405, 9.805873630456754], orientation_wxyz: [0.7639061968541451, -0.48632190757095795, -0.32853707893313067, -0.26833134813224246]}
    motion: {type: static}
  - id: "static_89"
    shape: {type: sphere, radius: 1.0201169775133068}
    pose: {position: [53.225917784190976, 8.901686902261382, 4.831270634789927], orientation_wxyz: [0.3141431394796357, -0.6502046082275714, 0.11675352045802823, 0.6818479821911665]}
    motion: {type: static}
  - id: "static_90"
    shape: {type: sphere, radius: 1.3628724139825}
    pose: {position: [22.597007690494618, 8.412134672678281, 7.607101495122826], orientation_wxyz: [0.7498014542894241, -0.48277504766496954, 0.14324304379232378, -0.42919396885634536]}
    motion: {type: static}
  - id: "static_91"
    shape: {type: sphere, radius: 1.3743292272175898}
    pose: {position: [50.936561118595996, 6.006059124327589, 7.610745808781592], orientation_wxyz: [0.6513557901484288, -0.29333924076870055, -0.6313729521670044, -0.301754734407399]}
    motion: {type: static}
  - id: "static_92"
    shape: {type: sphere, radius: 0.8909124621005238}
    pose: {position: [16.151375658970377, 4.605987749042432, 3.384982064391364], orientation_wxyz: [-0.17333164438836102, -0.717722886284056, -0.2392519941756611, 0.630546178198457]}
    motion: {type: static}
  - id: "static_93"
    shape: {type: sphere, radius: 1.494300359089038}
    pose: {position: [41.99475089876081, 7.596648582641386, 0.3878812968695522], orientation_wxyz: [0.6944280763761722, -0.06943145738914452, -0.6294683488219568, 0.3416409186509541]}
    motion: {type: static}
  - id: "static_94"
    shape: {type: sphere, radius: 1.1480519855149574}
    pose: {position: [4.916634429284525, -1.846898521852081, 3.5691747511438265], orientation_wxyz: [0.6808604087242697, -0.0638255289826214, 0.7296250620048654, -0.0016354131909565028]}
    motion: {type: static}
  - id: "static_95"
    shape: {type: sphere, radius: 1.1826469151795556}
    pose: {position: [9.229697170558826, 9.283832663323036, 7.892056812026407], orientation_wxyz: [0.38416680536204595, 0.870835625909243, 0.1301627406690432, 0.2777027894110901]}
    motion: {type: static}
  - id: "static_96"
    shape: {type: sphere, radius: 1.2400492259069773}
    pose: {position: [51.61227652079676, 4.088791472004763, 3.5157798041961676], orientation_wxyz: [0.029182348214431497, 0.8704434643075384, -0.2713463560415228, -0.4096922272388992]}
    motion: {type: static}
  - id: "static_97"
    shape: {type: sphere, radius: 0.0689264568205137}
    pose: {position: [30.215610402400333, 4.047871302120154, 4.841326998492963], orientation_wxyz: [0.9013816911234618, 0.24483776385864892, 0.22487113133693915, -0.2774860187240964]}
    motion: {type: static}
  - id: "static_98"
    shape: {type: sphere, radius: 1.234412103443267}
    pose: {position: [35.6215107838434, 7.268284323102662, 7.7147549951379535], orientation_wxyz: [0.308206598359969, -0.8374483580612412, 0.4499651664480148, -0.034932639340854735]}
    motion: {type: static}
  - id: "static_99"
    shape: {type: sphere, radius: 0.36030221476711605}
    pose: {position: [41.40854700973757, 6.514586593283255, 6.2919799801506056], orientation_wxyz: [0.053536588371346866, -0.4423075751301409, 0.27330313155094854, -0.8525275602421875]}
    motion: {type: static}
  - id: "static_100"
    shape: {type: sphere, radius: 0.6179439832088574}
    pose: {position: [54.40696521829328, 6.573346477407455, 9.941187655317002], orientation_wxyz: [0.5242366225403733, 0.8265599396517124, -0.18244712652645817, -0.09320770232474634]}
    motion: {type: static}
  - id: "static_101"
    shape: {type: sphere, radius: 1.244914180744394}
    pose: {position: [0.9243742293533175, -8.160344100082144, 6.717012023776469], orientation_wxyz: [0.34589286730798086, 0.6048471501752384, -0.704073340538851, 0.13710864455904742]}
    motion: {type: static}
  - id: "static_102"
    shape: {type: sphere, radius: 0.20929092593995063}
    pose: {position: [11.953015259874494, -4.70996472486461, 6.138544562076479], orientation_wxyz: [0.8381696377376128, 0.033325498329134076, 0.5185093393476724, -0.16585877892096573]}
    motion: {type: static}
  - id: "static_103"
    shape: {type: sphere, radius: 1.1631563955848316}
    pose: {position: [40.83072725642456, 5.281143405359813, 8.344175133188106], orientation_wxyz: [0.5911393602092814, -0.5664684245619455, 0.3858802038246229, 0.4251637908876251]}
    motion: {type: static}
  - id: "static_104"
    shape: {type: sphere, radius: 1.245631958194853}
    pose: {position: [28.51044969334285, -4.904716774648914, 7.547116269349022], orientation_wxyz: [0.07361936000975608, -0.1567818167841216, -0.1324064995329589, -0.9759447579853341]}
    motion: {type: static}
  - id: "static_105"
    shape: {type: sphere, radius: 1.1650278003591068}
    pose: {position: [13.884447807203335, 4.817604625852239, 6.322949880147956], orientation_wxyz: [0.593278988953482, -0.39176110643572626, -0.5925769507950136, -0.37867642405763]}
    motion: {type: static}
  - id: "static_106"
    shape: {type: sphere, radius: 0.9543437088598353}
    pose: {position: [43.35514323325572, -9.885516292168347, 7.7879966638168145], orientation_wxyz: [0.23840695740418874, 0.021705296580033645, 0.6684979479639285, -0.7041317322274766]}
    motion: {type: static}
  - id: "static_107"
    shape: {type: sphere, radius: 0.8035644664997281}
    pose: {position: [28.183597822856065, -0.49800217382105494, 2.8410650710347585], orientation_wxyz: [0.9071828446596102, -0.21917571569164584, -0.3554661073490976, -0.05123610575006916]}
    motion: {type: static}
  - id: "static_108"
    shape: {type: sphere, radius: 0.4075265175518137}
    pose: {position: [12.038890918311537, 4.202291588278101, 2.712963579460914], orientation_wxyz: [0.6485772579553284, 0.30776774919576877, 0.11784679269918628, 0.6861039910018254]}
    motion: {type: static}
  - id: "static_109"
    shape: {type: sphere, radius: 0.34580435654932323}
    pose: {position: [29.58169130280811, -9.258283073816573, 5.497130309843341], orientation_wxyz: [0.4914868841493684, 0.09841209276175569, 0.5801851983414805, 0.6419819610649928]}
    motion: {type: static}
  - id: "static_110"
    shape: {type: sphere, radius: 0.7276602157150049}
    pose: {position: [40.8902560625854, 7.050413208233785, 8.642039743145101], orientation_wxyz: [0.1583344363607006, 0.47405862379296626, -0.8379324293256637, -0.21924386275161664]}
    motion: {type: static}
  - id: "static_111"
    shape: {type: sphere, radius: 0.3381573951577664}
    pose: {position: [0.18197823884561481, -3.126898862058707, 9.096516670321064], orientation_wxyz: [0.31525074306807205, 0.009231416525053132, -0.8101403884946407, 0.49417031565414987]}
    motion: {type: static}
  - id: "static_112"
    shape: {type: sphere, radius: 0.5401880627940995}
    pose: {position: [52.082276068877874, 6.066318190979455, 2.613249982072614], orientation_wxyz: [0.14458454682518967, 0.6574080722654956, -0.7114444154345415, -0.20188308271502856]}
    motion: {type: static}
  - id: "static_113"
    shape: {type: sphere, radius: 1.294812131447659}
    pose: {position: [39.71434135407287, 1.0652861089279302, 9.572658885677507], orientation_wxyz: [0.7749121761393858, 0.41126935687145405, 0.4254611991541475, 0.22215175755275243]}
    motion: {type: static}
  - id: "static_114"
    shape: {type: sphere, radius: 0.6284259925853982}
    pose: {position: [14.89714224123301, -5.134516544679151, 6.73401448393829], orientation_wxyz: [0.5228721216112526, 0.48037339419829206, 0.01122867290676502, 0.7040739048515521]}
    motion: {type: static}
  - id: "static_115"
    shape: {type: sphere, radius: 0.34499546455313035}
    pose: {position: [18.053416399947405, 1.7596742147099071, 1.5065177539901886], orientation_wxyz: [0.3013907307526364, 0.371209286083737, -0.00254959485145545, -0.878271480185761]}
    motion: {type: static}
  - id: "static_116"
    shape: {type: sphere, radius: 0.7822677005526705}
    pose: {position: [5.323026101038124, -7.041131921165816, 4.959728926058263], orientation_wxyz: [0.6900553980707651, 0.34232208034485634, 0.48508424199389827, -0.4139232043156954]}
    motion: {type: static}
  - id: "static_117"
    shape: {type: sphere, radius: 0.785811401084445}
    pose: {position: [42.03667660864671, -9.617261602441937, 1.7306244753708722], orientation_wxyz: [0.7101879170309862, 0.07369207229707175, 0.699607042185985, -0.02743332840779472]}
    motion: {type: static}
  - id: "static_118"
    shape: {type: sphere, radius: 0.48729712033273037}
    pose: {position: [34.08031015498578, -6.042051069641845, 5.0324919421143015], orientation_wxyz: [0.7852257011558242, 0.27821347259564366, -0.5375212718479089, -0.13072392367743396]}
    motion: {type: static}
  - id: "static_119"
    shape: {type: sphere, radius: 0.2128323057379825}
    pose: {position: [59.66108306293081, -0.03092165458008367, 8.112590575665516], orientation_wxyz: [0.869034449613381, 0.020547557301976244, 0.39913691813029184, 0.2916275773303042]}
    motion: {type: static}
  - id: "static_120"
    shape: {type: sphere, radius: 0.5746563232189045}
    pose: {position: [56.009486450635826, 5.7967962454161786, 4.201768107313533], orientation_wxyz: [0.1913053556793344, -0.9794177307330186, 0.0368929308078921, -0.05274543838657324]}
    motion: {type: static}
  - id: "static_121"
    shape: {type: sphere, radius: 0.4927188274112811}
    pose: {position: [23.391140771351036, -2.306961917218411, 5.624230997210916], orientation_wxyz: [0.5142634616210324, 0.5260495374043395, -0.4944522785236696, 0.4629491554166446]}
    motion: {type: static}
  - id: "static_122"
    shape: {type: sphere, radius: 0.21697015078354498}
    pose: {position: [3.871584233732006, 4.59562744283031, 8.433514030191732], orientation_wxyz: [0.4519772688707475, 0.31180884130483144, 0.8350786979506362, -0.03369515005677354]}
    motion: {type: static}
  - id: "static_123"
    shape: {type: sphere, radius: 0.9937754119684353}
    pose: {position: [13.32052016911286, -0.18307175354278016, 2.8056864449173546], orientation_wxyz: [-0.2015904335731363, -0.6506096459039725, 0.4478930815706091, -0.5791892378400053]}
    motion: {type: static}
  - id: "static_124"
    shape: {type: sphere, radius: 1.187447920672868}
    pose: {position: [38.15174421857734, -7.690658618727458, 5.006625330408793], orientation_wxyz: [-0.10177875132872921, -0.1716202292744911, 0.8363403850834065, -0.5106097756215358]}
    motion: {type: static}
  - id: "static_125"
    shape: {type: sphere, radius: 1.3207665923524317}
    pose: {position: [40.599069874896, -0.6863456524502638, 1.6181551485922507], orientation_wxyz: [0.4558025395148497, -0.5454792250432867, -0.36859913316465936, -0.5990251572749269]}
    motion: {type: static}
  - id: "static_126"
    shape: {type: sphere, radius: 1.3642514585630032}
    pose: {position: [28.64076791527924, 4.698072378152165, 6.165781833366085], orientation_wxyz: [-0.1695827605279423, -0.20537389365620434, 0.7073225055042175, -0.6547962464335366]}
    motion: {type: static}
  - id: "static_127"
    shape: {type: sphere, radius: 0.9466963585917336}
    pose: {position: [16.64316549454823, -7.793588698890172, 9.969426945412522], orientation_wxyz: [0.6492566408294222, 0.07071642511653076, -0.6780308443512971, 0.33725239163851745]}
    motion: {type: static}
  - id: "static_128"
    shape: {type: sphere, radius: 1.142191602364904}
    pose: {position: [29.325253896000305, -5.968525540758423, 2.3676642193586117], orientation_wxyz: [-0.534746361513998, 0.36577387095778074, -0.6987834343708933, -0.3032449769096275]}
    motion: {type: static}
  - id: "static_129"
    shape: {type: sphere, radius: 0.8337525167489093}
    pose: {position: [3.7754345729251892, -6.899922947552691, 5.021079070122303], orientation_wxyz: [0.6423908417229169, -0.19532385934855895, -0.7308151022726312, -0.12284902413104526]}
    motion: {type: static}
  - id: "static_130"
    shape: {type: sphere, radius: 0.13364128028080652}
    pose: {position: [38.58015673857098, 5.348064844994298, 4.795545067548783], orientation_wxyz: [0.526292147446524, -0.5940670937972253, -0.5975002733806254, -0.1144302709667459]}
    motion: {type: static}
  - id: "static_131"
    shape: {type: sphere, radius: 1.0932750592799227}
    pose: {position: [39.65197280784301, -9.189870691598687, 3.77021017774394], orientation_wxyz: [0.7661145227437758, -0.32806077489702146, -0.05659146490602179, 0.5497654701005082]}
    motion: {type: static}
  - id: "static_132"
    shape: {type: sphere, radius: 0.3581971562899878}
    pose: {position: [14.707640256754273, 5.176256009487041, 7.395393400822803], orientation_wxyz: [0.8252416575495263, -0.19202594194849074, -0.529409631637289, -0.042751446681664224]}
    motion: {type: static}
  - id: "static_133"
    shape: {type: sphere, radius: 1.123071091955789}
    pose: {position: [9.641278361193667, 8.281003095865444, 3.3499418011316138], orientation_wxyz: [0.3383604453837215, 0.5426439494617964, -0.3125356143828745, 0.7024039029323171]}
    motion: {type: static}
  - id: "static_134"
    shape: {type: sphere, radius: 0.35680181546898077}
    pose: {position: [4.931447598464576, 7.247235127734562, 4.554283345684251], orientation_wxyz: [0.7503587117214668, -0.05915043831829761, -0.6422375789808006, -0.14489279324843557]}
    motion: {type: static}
  - id: "static_135"
    shape: {type: sphere, radius: 1.4732985835578902}
    pose: {position: [17.4015145101384, -8.684917136105126, 3.401587334127456], orientation_wxyz: [0.7122252360312066, 0.025946392248123396, 0.6973982810035799, -0.07548268372845712]}
    motion: {type: static}
  - id: "static_136"
    shape: {type: sphere, radius: 0.4317275961228491}
    pose: {position: [40.40575507721754, 5.3341685857176095, 9.72349624067912], orientation_wxyz: [0.024537355448325887, -0.7971194204635742, 0.2715813813792054, -0.5387412189498598]}
    motion: {type: static}
  - id: "static_137"
    shape: {type: sphere, radius: 0.5074966422617584}
    pose: {position: [7.052527642739676, 8.509958850824344, 1.6558355033093464], orientation_wxyz: [0.1468863748494946, 0.4886746828793447, 0.08774869010085237, 0.85552417533459]}
    motion: {type: static}
  - id: "static_138"
    shape: {type: sphere, radius: 0.5391218140441405}
    pose: {position: [15.152069873819274, 5.490138184748343, 1.855973028964636], orientation_wxyz: [0.7231578253031645, -0.37488498542683335, 0.5393491185443897, 0.21355686767161203]}
    motion: {type: static}
  - id: "static_139"
    shape: {type: sphere, radius: 0.6277335385842346}
    pose: {position: [18.625143269040592, 7.599052172995737, 1.5381138622001989], orientation_wxyz: [0.36482280811252243, -0.03540281423441076, 0.9221670713721923, 0.1235267254565231]}
    motion: {type: static}
  - id: "static_140"
    shape: {type: sphere, radius: 0.9345836780256959}
    pose: {position: [4.511430401718195, -8.546732811739584, 5.638212602425712], orientation_wxyz: [0.8148946729546597, 0.24714782695148016, 0.07900815542335235, -0.5182878881470016]}
    motion: {type: static}
  - id: "static_141"
    shape: {type: sphere, radius: 0.5357368970375831}
    pose: {position: [52.62620315047919, -8.800919615273415, 9.140177197495817], orientation_wxyz: [0.09809855999463855, 0.0917532687151863, 0.9011356625212382, 0.41220447345882383]}
    motion: {type: static}
  - id: "static_142"
    shape: {type: sphere, radius: 0.5671508199966424}
    pose: {position: [10.452055474400542, 7.548312792745513, 7.060552291844581], orientation_wxyz: [0.05636937105627897, 0.9600869394568569, 0.23359332600798083, 0.14314230938340416]}
    motion: {type: static}
  - id: "static_143"
    shape: {type: sphere, radius: 0.0944526344249411}
    pose: {position: [41.34594402752995, -1.3819695755598076, 0.9737125695916649], orientation_wxyz: [0.42019592399811817, 0.3873039183954181, 0.8159939558595732, -0.08709147060170695]}
    motion: {type: static}
  - id: "static_144"
    shape: {type: sphere, radius: 1.3814040379305244}
    pose: {position: [7.802070412624705, -3.341417524627543, 4.225229828049262], orientation_wxyz: [0.42806232488905854, -0.7095778365990939, -0.18677693611737625, -0.5276137943160026]}
    motion: {type: static}
  - id: "static_145"
    shape: {type: sphere, radius: 0.35285099372039924}
    pose: {position: [28.942634511813196, 1.8529494817768377, 0.8772996016715329], orientation_wxyz: [0.6788199694257766, 0.2393105955244552, 0.665886027850765, -0.1962898007835574]}
    motion: {type: static}
  - id: "static_146"
    shape: {type: sphere, radius: 1.345402138522883}
    pose: {position: [3.9570884056217004, -1.6805144586652325, 1.29908698161032], orientation_wxyz: [0.13317853768515137, 0.5723775041996728, -0.771300247248299, -0.24442462719806113]}
    motion: {type: static}
  - id: "static_147"
    shape: {type: sphere, radius: 1.164365495687289}
    pose: {position: [6.053387832955817, 6.797370053237014, 6.597924545448218], orientation_wxyz: [-0.26644500185643694, -0.5105635963890284, -0.7033944308969495, 0.4166151096770029]}
    motion: {type: static}
  - id: "static_148"
    shape: {type: sphere, radius: 0.7059181053304513}
    pose: {position: [14.406166964361521, -8.250161117810435, 2.1355867107632474], orientation_wxyz: [0.3781124932055133, 0.423787500497494, -0.37779742938865857, 0.7312347087299119]}
    motion: {type: static}
  - id: "static_149"
    shape: {type: sphere, radius: 1.4793600480495082}
    pose: {position: [51.816371091610776, -1.386042843644919, 9.447352408001793], orientation_wxyz: [0.8125662770435945, 0.18215605218509232, -0.4632065279558495, 0.30330666086148067]}
    motion: {type: static}
  - id: "static_150"
    shape: {type: sphere, radius: 0.44557371035299115}
    pose: {position: [8.51457066319712, -7.301046259224524, 7.928507207974751], orientation_wxyz: [-0.14804661718038722, -0.4824990568664798, -0.5152592558336281, 0.6926649684675681]}
    motion: {type: static}
  - id: "static_151"
    shape: {type: sphere, radius: 0.6012239651558917}
    pose: {position: [47.23775660651672, -8.218713008152793, 6.751639995506864], orientation_wxyz: [0.7262596500918519, -0.1461618734262899, 0.643144533073982, -0.19377496479686943]}
    motion: {type: static}
  - id: "static_152"
    shape: {type: sphere, radius: 1.2941600964572246}
    pose: {position: [36.061035293169326, -7.595381397562557, 8.06983911181522], orientation_wxyz: [0.5104491173111576, 0.8165749925973415, -0.06511843710325854, 0.26154649538875663]}
    motion: {type: static}
  - id: "static_153"
    shape: {type: sphere, radius: 0.5074217468836074}
    pose: {position: [24.069941215520988, -1.2285607201039088, 3.6758204777211514], orientation_wxyz: [0.6585567689570245, -0.09502305644103254, -0.724574272067173, -0.1796266268230154]}
    motion: {type: static}
  - id: "static_154"
    shape: {type: sphere, radius: 0.4421868588135756}
    pose: {position: [27.895106742273924, -9.160545885508624, 9.340705494556202], orientation_wxyz: [-0.031336540578200456, 0.7103594131418235, 0.11322003046560025, 0.6939659574408268]}
    motion: {type: static}
  - id: "static_155"
    shape: {type: sphere, radius: 0.5178757979432318}
    pose: {position: [12.45821315651093, 3.8881419205784518, 3.733747628322792], orientation_wxyz: [0.5082865695446124, -0.665331063068994, 0.07019290373124262, -0.5422658905019093]}
    motion: {type: static}
  - id: "static_156"
    shape: {type: sphere, radius: 0.668443527904359}
    pose: {position: [22.73809349445655, 9.335222021126484, 6.749871832041615], orientation_wxyz: [0.5151122327191208, 0.5141421181852367, -0.4884841902653011, 0.481352745782107]}
    motion: {type: static}
  - id: "static_157"
    shape: {type: sphere, radius: 1.4697135841894635}
    pose: {position: [7.951451158176928, 5.12723253059786, 6.468372187720366], orientation_wxyz: [0.022480744305779406, 0.16486908929578767, -0.8720711733540117, -0.460222411595951]}
    motion: {type: static}
  - id: "static_158"
    shape: {type: sphere, radius: 0.9644771333629154}
    pose: {position: [50.39744310710424, 3.426013226996913, 9.807240222218901], orientation_wxyz: [0.37014926576341395, 0.6029634792260232, 0.20930322171477378, -0.6749938704568145]}
    motion: {type: static}
  - id: "static_159"
    shape: {type: sphere, radius: 0.4142045861982648}
    pose: {position: [9.813866835416253, 9.32923437176403, 3.2467815484381592], orientation_wxyz: [0.15646255286518773, -0.2916693821408132, -0.7203022328725514, 0.6096007992049565]}
    motion: {type: static}
  - id: "static_160"
    shape: {type: sphere, radius: 0.9913884098030464}
    pose: {position: [51.5234778491619, -1.6470635217209164, 7.882254663370309], orientation_wxyz: [0.49948400003113336, -0.5823421401608118, -0.3480175358501601, 0.5387737560856197]}
    motion: {type: static}
  - id: "static_161"
    shape: {type: sphere, radius: 0.4471600172716836}
    pose: {position: [50.240715290172965, 8.254442144544637, 9.065727580269684], orientation_wxyz: [0.6975905348133593, 0.5527753849705002, 0.018105655941342613, -0.45549863307419536]}
    motion: {type: static}
  - id: "static_162"
    shape: {type: sphere, radius: 1.4577252947494423}
    pose: {position: [41.1680220249507, 1.624814128428099, 2.9070592651953064], orientation_wxyz: [-0.18045584614239085, 0.6635586476616535, -0.6501655338401748, -0.32312596199128263]}
    motion: {type: static}
  - id: "static_163"
    shape: {type: sphere, radius: 1.441318321292403}
    pose: {position: [9.057256895307315, 6.694964598212131, 8.710252250830443], orientation_wxyz: [0.359117843297747, 0.6250260501270112, -0.295112201880192, 0.6271248676214545]}
    motion: {type: static}
  - id: "static_164"
    shape: {type: sphere, radius: 0.27529852761501067}
    pose: {position: [34.59120486609139, 0.7538589564631728, 8.087072329598055], orientation_wxyz: [-0.2546563904586822, 0.19662835470300605, 0.8083627114449518, 0.49298797112172]}
    motion: {type: static}
  - id: "static_165"
    shape: {type: sphere, radius: 0.7301655998105099}
    pose: {position: [27.09174833139755, -8.127465213205339, 2.1214337587330503], orientation_wxyz: [0.41448776026050127, -0.4383760073937927, -0.76879086967748, 0.21210132351368027]}
    motion: {type: static}
  - id: "static_166"
    shape: {type: sphere, radius: 0.08484485588772278}
    pose: {position: [35.925766895986214, 4.787052571404367, 7.899280416559888], orientation_wxyz: [0.7936236608979386, -0.33376995340362103, 0.434870089851752, 0.2639073853082318]}
    motion: {type: static}
  - id: "static_167"
    shape: {type: sphere, radius: 0.4530205375825969}
    pose: {position: [32.16138469929517, -0.5170646667060641, 0.8010678862699205], orientation_wxyz: [0.5927453665491806, -0.7351068898897216, 0.2617171040591738, 0.19943657717183613]}
    motion: {type: static}
  - id: "static_168"
    shape: {type: sphere, radius: 1.10155338742224}
    pose: {position: [29.74934466918634, 7.519991609132319, 1.2514550407359648], orientation_wxyz: [0.25916618420365317, 0.6633409106878612, 0.24731795045174437, -0.6569973794144583]}
    motion: {type: static}
  - id: "static_169"
    shape: {type: sphere, radius: 1.490255097420468}
    pose: {position: [49.44272647229185, -8.833289541520642, 6.298846426150501], orientation_wxyz: [0.6232360623780471, 0.08612080561084529, -0.7534787073854011, 0.19086606536854842]}
    motion: {type: static}
  - id: "static_170"
    shape: {type: sphere, radius: 0.5879060996902318}
    pose: {position: [18.515853514546006, -0.93267993776381, 3.472284439310701], orientation_wxyz: [0.8386357238610077, 0.1419336640945177, -0.20909108809013738, -0.48252033588452087]}
    motion: {type: static}
  - id: "static_171"
    shape: {type: sphere, radius: 0.15192069294436622}
    pose: {position: [11.93328642850679, 0.3331176421489541, 6.061745592490021], orientation_wxyz: [0.6514058146023674, 0.10187686153518097, 0.7518176731629148, 0.007858505320240683]}
    motion: {type: static}
  - id: "static_172"
    shape: {type: sphere, radius: 1.2382678187821219}
    pose: {position: [6.733982481794372, 8.738123876917445, 0.42658665099729265], orientation_wxyz: [0.9693600363525983, 0.0398971251303222, -0.04760998837502065, -0.23766074210048907]}
    motion: {type: static}
  - id: "static_173"
    shape: {type: sphere, radius: 0.7944227416869837}
    pose: {position: [33.75819961616885, 8.569322248615347, 6.172206305892657], orientation_wxyz: [0.4416858188723673, -0.8879782963487893, 0.12662989274008665, 0.019314577012769306]}
    motion: {type: static}
  - id: "static_174"
    shape: {type: sphere, radius: 0.7364172611946339}
    pose: {position: [39.75971352057735, 1.7668225280438232, 5.86973534142405], orientation_wxyz: [0.5973897873435243, -0.16047168836929007, -0.7122444021814611, -0.33178636314764554]}
    motion: {type: static}
  - id: "static_175"
    shape: {type: sphere, radius: 0.8749139742454227}
    pose: {position: [10.815903038646868, -7.901504183223778, 3.828488679848193], orientation_wxyz: [-0.13871695642769155, -0.622548906637175, 0.6910618762387146, -0.34003521590229957]}
    motion: {type: static}
  - id: "static_176"
    shape: {type: sphere, radius: 1.1598309981006727}
    pose: {position: [59.25639378702805, -6.893399239890153, 5.687001449320519], orientation_wxyz: [0.8187645367445612, 0.2208852477641467, -0.41215661792840574, 0.33310848531289927]}
    motion: {type: static}
  - id: "static_177"
    shape: {type: sphere, radius: 0.6156028033646608}
    pose: {position: [21.70528758865575, -5.4837183347288265, 5.088986675014031], orientation_wxyz: [0.6710156112473877, -0.21979826421378415, 0.6717140071551675, 0.22411395561733638]}
    motion: {type: static}
  - id: "static_178"
    shape: {type: sphere, radius: 0.9310835014406175}
    pose: {position: [15.110786713383666, 5.432473854179465, 8.70273922673008], orientation_wxyz: [0.7801465907916387, 0.043333771092071885, 0.623427547133738, -0.028837035803529965]}
    motion: {type: static}
  - id: "static_179"
    shape: {type: sphere, radius: 1.0016790232766883}
    pose: {position: [5.81593535046596, 0.5048551354834867, 3.652424152935061], orientation_wxyz: [0.42270132914436753, -0.5812112422196976, -0.34641378225048197, -0.602921694520886]}
    motion: {type: static}
  - id: "static_180"
    shape: {type: sphere, radius: 0.9066294368516089}
    pose: {position: [5.69170657746154, -9.139775809418186, 8.223012734106861], orientation_wxyz: [-0.11110849262916457, 0.7118919362876515, -0.1274472102922758, -0.6816318526176793]}
    motion: {type: static}
  - id: "static_181"
    shape: {type: sphere, radius: 0.15709183129536608}
    pose: {position: [48.29534930988327, -8.378913985734457, 2.999786895884844], orientation_wxyz: [0.6144565691933983, 0.21652171852945765, 0.5356618759779439, 0.5372409372003577]}
    motion: {type: static}
  - id: "static_182"
    shape: {type: sphere, radius: 0.7778060027321322}
    pose: {position: [49.983550071005894, 0.6673025345693127, 9.911415517785489], orientation_wxyz: [-0.5894196314887726, -0.08984496799844433, -0.7945049922239188, 0.11521370175577511]}
    motion: {type: static}
  - id: "static_183"
    shape: {type: sphere, radius: 1.3552332384589085}
    pose: {position: [39.50031276665681, 1.0902625355095665, 6.886628368315973], orientation_wxyz: [-0.1099422312469212, -0.5081476568180078, 0.3004202623606322, -0.7996538817650957]}
    motion: {type: static}
  - id: "static_184"
    shape: {type: sphere, radius: 0.855062898723483}
    pose: {position: [26.99484888120645, -7.103628745080277, 7.369281487470354], orientation_wxyz: [0.38221396768584914, -0.17312780123128071, -0.12946135614416632, 0.8984314134156128]}
    motion: {type: static}
  - id: "static_185"
    shape: {type: sphere, radius: 0.7920954208086985}
    pose: {position: [7.946455068648827, -8.160639591719612, 7.266756801767935], orientation_wxyz: [-0.1437000718166695, 0.32050299054739073, 0.45045425527072047, 0.8208039268415837]}
    motion: {type: static}
  - id: "static_186"
    shape: {type: sphere, radius: 0.9548610756046367}
    pose: {position: [32.66139178221353, -2.884268370495377, 1.0969584341430383], orientation_wxyz: [0.45999147314875566, 0.6599116876445271, 0.275539210869177, 0.526310319501889]}
    motion: {type: static}
  - id: "static_187"
    shape: {type: sphere, radius: 1.4252847942584865}
    pose: {position: [16.79015061000399, -9.447647354186943, 0.8874911434753119], orientation_wxyz: [0.6519730916792535, 0.5494347872553482, 0.49394514381470933, -0.17050131137833457]}
    motion: {type: static}
  - id: "static_188"
    shape: {type: sphere, radius: 1.0216398767457335}
    pose: {position: [2.562824552733669, 3.3339297695483836, 0.11156278271545639], orientation_wxyz: [0.6666047421395871, -0.3581043843268315, -0.5451593158562512, -0.3608333244284122]}
    motion: {type: static}
  - id: "static_189"
    shape: {type: sphere, radius: 0.33297974937240626}
    pose: {position: [54.54909369738256, -8.329102961720737, 6.021077579549212], orientation_wxyz: [0.32377704512501226, -0.6380238882448526, -0.29835715611805397, -0.631725375833663]}
    motion: {type: static}
  - id: "static_190"
    shape: {type: sphere, radius: 0.5491111914967021}
    pose: {position: [16.746270227843787, -3.2722431502384763, 7.004096899477511], orientation_wxyz: [0.452918895387916, 0.5490735881635296, -0.5170793718923314, 0.47540676493424955]}
    motion: {type: static}
  - id: "static_191"
    shape: {type: sphere, radius: 0.9847163684456628}
    pose: {position: [33.0278210988236, -3.390678104203049, 3.106727329157292], orientation_wxyz: [0.4361790389497059, 0.30195240148313074, 0.614888979052102, -0.5835101855664087]}
    motion: {type: static}
  - id: "static_192"
    shape: {type: sphere, radius: 0.7343644295965996}
    pose: {position: [59.6308471307454, -2.249886091763857, 9.713899494596324], orientation_wxyz: [0.9522535694996082, 0.21361971831096885, 0.18833397812557046, 0.11004575415432682]}
    motion: {type: static}
  - id: "static_193"
    shape: {type: sphere, radius: 0.7850437166642023}
    pose: {position: [22.885121482533844, 1.714008065693502, 7.484153411670422], orientation_wxyz: [-0.38980323601985234, -0.3814863403230326, 0.7953216995685841, -0.26454678892537986]}
    motion: {type: static}
  - id: "static_194"
    shape: {type: sphere, radius: 0.8432966026523243}
    pose: {position: [49.73581225800372, -4.374883244971444, 9.128760171208542], orientation_wxyz: [-0.06546366491275618, -0.5936529027873243, -0.439542107577343, 0.6708900619735261]}
    motion: {type: static}
  - id: "static_195"
    shape: {type: sphere, radius: 0.22496507333910437}
    pose: {position: [40.45407453225755, -5.908074701947667, 6.933734938938615], orientation_wxyz: [0.018249067455185175, 0.5984575957642504, 0.05435262846509309, 0.7991002874408347]}
    motion: {type: static}
  - id: "static_196"
    shape: {type: sphere, radius: 0.7656788824864004}
    pose: {position: [50.35625987825984, 1.1352124449897758, 9.856684221512072], orientation_wxyz: [-0.5023843332765245, -0.494765569318814, 0.5079092378521963, -0.49481836990893213]}
    motion: {type: static}
  - id: "static_197"
    shape: {type: sphere, radius: 0.9397620683958512}
    pose: {position: [15.453765117343625, 7.622168424482634, 0.7967639440018137], orientation_wxyz: [0.6484605845164136, -0.2238831485830901, -0.508181189712484, -0.5206986504030495]}
    motion: {type: static}
  - id: "static_198"
    shape: {type: sphere, radius: 0.3683824409748684}
    pose: {position: [37.83209345680443, -8.562934488487393, 7.455621965213767], orientation_wxyz: [0.49670215205031776, 0.5403139244482082, 0.3347593819947817, -0.5910025307580591]}
    motion: {type: static}
  - id: "static_199"
    shape: {type: sphere, radius: 1.1795121035573533}
    pose: {position: [17.071974472494155, -6.867063391772228, 9.45098778285089], orientation_wxyz: [0.2668705414577908, -0.7732030454072504, -0.5047197850540667, -0.27603460516746037]}
    motion: {type: static}
  - id: "static_200"
    shape: {type: sphere, radius: 0.6441458592440031}
    pose: {position: [44.59490088910098, -0.6790592233845807, 6.230420491132876], orientation_wxyz: [0.09356066418817632, 0.6475797175742843, 0.38951878882518265, 0.6481990625226483]}
    motion: {type: static}
  - id: "static_201"
    shape: {type: sphere, radius: 0.41594001603849656}
    pose: {position: [28.26271486573659, -1.7482577574945442, 4.558042712620512], orientation_wxyz: [0.09834211228905748, 0.8981928866383692, 0.2794545426449326, 0.32478227466700194]}
    motion: {type: static}
  - id: "static_202"
    shape: {type: sphere, radius: 0.5977934512163764}
    pose: {position: [42.56751664794833, -4.150732352663313, 8.276934274931927], orientation_wxyz: [0.8480987610317726, 0.21452347574633193, 0.27889993322103696, -0.39613507436149376]}
    motion: {type: static}
  - id: "static_203"
    shape: {type: sphere, radius: 0.3361819295624406}
    pose: {position: [51.24951972785191, 9.65901365101109, 4.402328097558652], orientation_wxyz: [0.5911085525211657, -0.01819852714972378, -0.8029678502802753, 0.07417630458702013]}
    motion: {type: static}
  - id: "static_204"
    shape: {type: sphere, radius: 0.2811082377006161}
    pose: {position: [3.0489624035920437, 4.194357665953866, 0.07341428851751819], orientation_wxyz: [0.4181715791759286, -0.5987613174057913, -0.23766861195503142, -0.640414745332554]}
    motion: {type: static}
  - id: "static_205"
    shape: {type: sphere, radius: 0.2667300208968064}
    pose: {position: [33.26116051031181, -0.5253370288443744, 6.666560316454326], orientation_wxyz: [0.8922502018881046, 0.40493698210394524, -0.1653619751543572, 0.11212062668499369]}
    motion: {type: static}
  - id: "static_206"
    shape: {type: sphere, radius: 0.6395530316616225}
    pose: {position: [18.75248856468304, 5.096322940278348, 2.706468349705029], orientation_wxyz: [0.3745076761679351, 0.7349560401098986, -0.4263601763897809, 0.37121505840435026]}
    motion: {type: static}
  - id: "static_207"
    shape: {type: sphere, radius: 0.7418832833421505}
    pose: {position: [22.004893502906697, -4.988206817108283, 5.3088388250086025], orientation_wxyz: [0.8716312031743605, 0.06307847831321933, -0.48539576387328875, -0.02590566811282763]}
    motion: {type: static}
  - id: "static_208"
    shape: {type: sphere, radius: 1.471310741071687}
    pose: {position: [0.5146923447434526, -2.1478259153279105, 1.6053267609930844], orientation_wxyz: [-0.013913556388205128, 0.6060357019091994, -0.4788945499517978, -0.6349701969277938]}
    motion: {type: static}
  - id: "static_209"
    shape: {type: sphere, radius: 0.36826974150705344}
    pose: {position: [6.702023257016993, 9.459879525066263, 8.230467490175723], orientation_wxyz: [0.5421348550572047, 0.07730050715737777, -0.810600406298289, 0.20746424230301538]}
    motion: {type: static}
  - id: "static_210"
    shape: {type: sphere, radius: 0.09727635578392133}
    pose: {position: [28.14584899794803, 0.4863149317053903, 0.8800085491187049], orientation_wxyz: [0.4572495894981555, 0.6913159972717573, -0.18475531579296597, 0.5280818857962895]}
    motion: {type: static}
  - id: "static_211"
    shape: {type: sphere, radius: 0.2514934250463552}
    pose: {position: [42.80704555852317, 7.251253441810924, 1.1826841152949774], orientation_wxyz: [0.7921972443861965, -0.10646655231314182, 0.3012422975592832, 0.5199437252113677]}
    motion: {type: static}
  - id: "static_212"
    shape: {type: sphere, radius: 1.316756089641008}
    pose: {position: [35.65325009332631, -2.313422119894639, 0.21100707447005318], orientation_wxyz: [0.9645222804983403, 0.23486658113917908, 0.07170876259374459, 0.09691394560922745]}
    motion: {type: static}
  - id: "static_213"
    shape: {type: sphere, radius: 0.6170354107477595}
    pose: {position: [9.880207091707307, -5.535623952910623, 9.476278611569748], orientation_wxyz: [-0.15229703913576306, -0.7639390973967184, 0.4278082708808732, -0.4584569234999992]}
    motion: {type: static}
  - id: "static_214"
    shape: {type: sphere, radius: 1.23821378938188}
    pose: {position: [52.089731318106516, -4.44413247682979, 2.046850373087481], orientation_wxyz: [0.4776656139928448, -0.6390960469640592, 0.13119840622651985, 0.5883695965695142]}
    motion: {type: static}
  - id: "static_215"
    shape: {type: sphere, radius: 0.7517687494209834}
    pose: {position: [31.533767419006573, -6.229357443196452, 5.38546737197812], orientation_wxyz: [0.8162736356930652, 0.5191871252073842, -0.1270511551739608, -0.21908921621175015]}
    motion: {type: static}
  - id: "static_216"
    shape: {type: sphere, radius: 0.2338693466435448}
    pose: {position: [5.510726711900736, -5.692760749855332, 1.2717350376897052], orientation_wxyz: [0.8311086222989651, 0.17276049133661137, -0.0904328492806108, -0.5208014692226195]}
    motion: {type: static}
  - id: "static_217"
    shape: {type: sphere, radius: 0.4473499402811704}
    pose: {position: [59.7706609782961, -1.3895859337824703, 6.881763364997769], orientation_wxyz: [0.3132993764153244, -0.8565967203802254, -0.02941607689312617, -0.40892573138875565]}
    motion: {type: static}
  - id: "static_218"
    shape: {type: sphere, radius: 0.08971392697838526}
    pose: {position: [20.400166394235782, 8.629752108540888, 4.335013369439746], orientation_wxyz: [0.3578845353321612, 0.3742425578810789, -0.8553264658293207, 0.016667456093660743]}
    motion: {type: static}
  - id: "static_219"
    shape: {type: sphere, radius: 0.9579742646987537}
    pose: {position: [52.032680774780395, -4.2609236476980445, 4.377398917471595], orientation_wxyz: [0.8396627808208451, -0.042045462666943104, -0.5243299118701428, -0.13519148305857243]}
    motion: {type: static}
  - id: "static_220"
    shape: {type: sphere, radius: 0.6726056534095219}
    pose: {position: [22.907137166616813, 2.258071779913598, 9.331018041420865], orientation_wxyz: [0.0018577994493698125, 0.6772446406598731, -0.42630966159478284, -0.599663503733241]}
    motion: {type: static}
  - id: "static_221"
    shape: {type: sphere, radius: 0.8258118793219621}
    pose: {position: [49.34678373042227, -7.725828388968372, 3.6684866511841308], orientation_wxyz: [0.7028229138667292, 0.1376696129245473, -0.661560464963501, 0.22231684735611446]}
    motion: {type: static}
  - id: "static_222"
    shape: {type: sphere, radius: 0.8260558989136538}
    pose: {position: [56.901576091966156, 4.507348493710968, 5.089969245655698], orientation_wxyz: [0.9248958472847851, -0.33518744606605194, -0.023331656579878006, 0.1779682035542182]}
    motion: {type: static}
  - id: "static_223"
    shape: {type: sphere, radius: 1.2332063417037133}
    pose: {position: [50.83083783948064, -8.108021194597903, 6.023916129382865], orientation_wxyz: [-0.08244534578313734, 0.3434947512606776, 0.9303050510944111, 0.09872503594980037]}
    motion: {type: static}
  - id: "static_224"
    shape: {type: sphere, radius: 0.9945023895389616}
    pose: {position: [48.15965761738179, -6.82040161896132, 4.927071671314004], orientation_wxyz: [0.909556189250302, 0.03593688707977098, 0.3926072906437823, 0.1314366542363019]}
    motion: {type: static}
  - id: "static_225"
    shape: {type: sphere, radius: 0.3978960538135379}
    pose: {position: [27.21997361313536, 0.8269897935171429, 5.590262015081602], orientation_wxyz: [0.6865379720918668, 0.18299234112897855, 0.6907583237967367, 0.1342846010145809]}
    motion: {type: static}
  - id: "static_226"
    shape: {type: sphere, radius: 0.21402223332022102}
    pose: {position: [0.5677689983156031, 9.235394926899403, 3.953252011802321], orientation_wxyz: [0.7191144188611057, -0.5371667744212512, -0.21181174927293114, 0.3866032745772644]}
    motion: {type: static}
  - id: "static_227"
    shape: {type: sphere, radius: 1.0472610854035467}
    pose: {position: [19.57179518820713, -9.561435356236576, 5.783710325688283], orientation_wxyz: [0.6122121986118182, -0.6975606119603974, -0.16026975147684724, -0.33603425907765594]}
    motion: {type: static}
  - id: "static_228"
    shape: {type: sphere, radius: 1.231544066683114}
    pose: {position: [42.786839765396174, 6.518718465271213, 0.5519897255953665], orientation_wxyz: [-0.012091732116241836, -0.410144644850618, 0.08836169914532632, -0.9076493653602916]}
    motion: {type: static}
  - id: "static_229"
    shape: {type: sphere, radius: 0.5256648059914709}
    pose: {position: [9.09748688075206, -8.620470772309252, 5.6337611008937225], orientation_wxyz: [0.8789069201933256, -0.28545965708855553, -0.3541515106887521, 0.14356920731146386]}
    motion: {type: static}
  - id: "static_230"
    shape: {type: sphere, radius: 1.2195113573735605}
    pose: {position: [13.123057242404384, -4.5806438120202175, 3.5556473702699876], orientation_wxyz: [0.3239939874312883, 0.8744846257653005, 0.19779589069628362, 0.30196244970552233]}
    motion: {type: static}
  - id: "static_231"
    shape: {type: sphere, radius: 1.154576763816608}
    pose: {position: [9.022253300868485, -9.2385829651276, 7.745609829582816], orientation_wxyz: [0.6874184337458624, 0.4171990768878545, -0.5372355873868074, -0.2545167005040319]}
    motion: {type: static}
  - id: "static_232"
    shape: {type: sphere, radius: 0.8132883999691289}
    pose: {position: [1.0838299855132516, -9.564194208760743, 8.533640346842226], orientation_wxyz: [0.4278377197715337, 0.3945944829599082, 0.07668400529215097, 0.8095490367424636]}
    motion: {type: static}
  - id: "static_233"
    shape: {type: sphere, radius: 0.2106965365119584}
    pose: {position: [56.49232845517309, 7.2947719561612665, 0.08058965354639458], orientation_wxyz: [0.6937525756177821, -0.6349347074246058, 0.29545064297847723, 0.16814933450634895]}
    motion: {type: static}
  - id: "static_234"
    shape: {type: sphere, radius: 0.6478954259953058}
    pose: {position: [57.65475191457846, 6.232182400628787, 9.505317523653016], orientation_wxyz: [0.7587431432111623, -0.4872885181152682, 0.24957084105738922, -0.3529492003631386]}
    motion: {type: static}
  - id: "static_235"
    shape: {type: sphere, radius: 0.9498494323517561}
    pose: {position: [54.9854589092629, -7.763927845620325, 3.585036577134627], orientation_wxyz: [0.8490811356222766, -0.2086945476259317, -0.48487904485349964, -0.020003069353237812]}
    motion: {type: static}
  - id: "static_236"
    shape: {type: sphere, radius: 0.4307655151660912}
    pose: {position: [26.75507030648127, -9.451856181188052, 5.406016949561046], orientation_wxyz: [0.4184427981704104, 0.09394654701039332, -0.133695349424729, 0.8934233176419455]}
    motion: {type: static}
  - id: "static_237"
    shape: {type: sphere, radius: 0.652246566291159}
    pose: {position: [1.9370574781570538, 1.2256326116364118, 8.181331563963553], orientation_wxyz: [0.24843910082625806, -0.9482207892517078, 0.09367334961600665, -0.1743004635198259]}
    motion: {type: static}
  - id: "static_238"
    shape: {type: sphere, radius: 0.8392212823079712}
    pose: {position: [26.122072580683163, 0.7567074082863705, 9.237234842046169], orientation_wxyz: [-0.33609750457554427, 0.3271504077132459, -0.7888895572807726, -0.3970696973636939]}
    motion: {type: static}
  - id: "static_239"
    shape: {type: sphere, radius: 0.49814892991212295}
    pose: {position: [56.567195138254185, -8.433019232057555, 4.591447395625719], orientation_wxyz: [-0.3119327876972161, -0.603427895244151, 0.4336250019042309, -0.5920659329198171]}
    motion: {type: static}
  - id: "static_240"
    shape: {type: sphere, radius: 0.837972441556085}
    pose: {position: [3.7135046795473103, 9.896347861873757, 7.697883174149094], orientation_wxyz: [0.9172058683848178, -0.3617679883645331, 0.10962233035779537, -0.1258581037599801]}
    motion: {type: static}
  - id: "static_241"
    shape: {type: sphere, radius: 1.4423688164067188}
    pose: {position: [5.645340637053922, -7.541649746570993, 2.268128825949456], orientation_wxyz: [0.5892241856125996, -0.25982808896657483, 0.5895669285494671, -0.48756031425239454]}
    motion: {type: static}
  - id: "static_242"
    shape: {type: sphere, radius: 0.26272040733096674}
    pose: {position: [57.60532270543849, 5.1717572538786065, 1.470425508993447], orientation_wxyz: [0.9053888579044339, 0.1767207697115739, -0.3841180839487601, -0.03865337137413691]}
    motion: {type: static}
  - id: "static_243"
    shape: {type: sphere, radius: 0.36311051407217637}
    pose: {position: [28.377264524204534, 6.255193560621912, 6.233050655727569], orientation_wxyz: [0.16436432060548697, 0.8281419682567401, -0.008914530704265122, -0.5358038649226711]}
    motion: {type: static}
  - id: "static_244"
    shape: {type: sphere, radius: 1.0303827119800522}
    pose: {position: [43.11535158088895, -4.986391596752242, 8.921809468241678], orientation_wxyz: [0.6790216946000376, 0.18568254810004498, -0.7102279069587482, -0.005277288182732487]}
    motion: {type: static}
  - id: "static_245"
    shape: {type: sphere, radius: 1.0109374535868707}
    pose: {position: [57.24096605264875, -5.721308437414095, 0.017829637719639635], orientation_wxyz: [0.33037963001997883, -0.12265980706914378, -0.8221020741327049, -0.44715998423866904]}
    motion: {type: static}
  - id: "static_246"
    shape: {type: sphere, radius: 0.4515182104152431}
    pose: {position: [40.238530018246934, 9.49379998368688, 9.596678322825348], orientation_wxyz: [0.05560315611311106, 0.6831969767028665, 0.030456909118769637, 0.727476842752575]}
    motion: {type: static}
  - id: "static_247"
    shape: {type: sphere, radius: 1.383405871112526}
    pose: {position: [52.91219195505038, -0.5537051941042463, 1.4029521943127954], orientation_wxyz: [0.03345256480373948, -0.5547848665575897, -0.7083930091245793, 0.4350563439028935]}
    motion: {type: static}
  - id: "static_248"
    shape: {type: sphere, radius: 1.4242725469774409}
    pose: {position: [36.51236333920401, 7.346548474480386, 8.353653619534247], orientation_wxyz: [0.4748309962882968, -0.17702182250524862, 0.26042668974119576, 0.8218130800803957]}
    motion: {type: static}
  - id: "static_249"
    shape: {type: sphere, radius: 0.1546133175567397}
    pose: {position: [47.89575820371746, 1.782240968149937, 8.092177863519748], orientation_wxyz: [-0.05356524462800846, 0.6432555781690983, 0.5717870561369455, 0.5063719859515592]}
    motion: {type: static}
  - id: "static_250"
    shape: {type: sphere, radius: 0.2437810003127608}
    pose: {position: [19.19956343261989, 9.96600113885544, 6.964576723573059], orientation_wxyz: [0.30659021120108865, 0.7958885799337997, -0.4867150849360241, 0.18887095282851266]}
    motion: {type: static}
  - id: "static_251"
    shape: {type: sphere, radius: 1.0715347722696567}
    pose: {position: [17.367541428388847, -2.025590623030613, 2.1123642744231894], orientation_wxyz: [0.01092212613666918, -0.5561807498374338, -0.15770490962963504, 0.8158877632062104]}
    motion: {type: static}
  - id: "static_252"
    shape: {type: sphere, radius: 0.8309151618411916}
    pose: {position: [57.14938134611065, 0.842064805190752, 3.9264968465261694], orientation_wxyz: [0.5764205178111433, 0.3801964628757997, -0.6759948971562962, 0.257334287030921]}
    motion: {type: static}
  - id: "static_253"
    shape: {type: sphere, radius: 0.15479759737673807}
    pose: {position: [18.567752493154583, -4.14293624402696, 1.651099013130265], orientation_wxyz: [0.16935477361523318, -0.31324340312220306, 0.3961294829578458, 0.8463326555118288]}
    motion: {type: static}
  - id: "static_254"
    shape: {type: sphere, radius: 0.2186520969138308}
    pose: {position: [45.24796887482248, 5.882559078649043, 8.46117823401364], orientation_wxyz: [0.6426700554538554, 0.7490148155620224, 0.13007023094410897, -0.09504599367503226]}
    motion: {type: static}
  - id: "static_255"
    shape: {type: sphere, radius: 0.22621461631931566}
    pose: {position: [55.576994666063975, 3.9413733828698145, 8.799086350622737], orientation_wxyz: [0.365936487334958, -0.6095186685476455, 0.3621721512134891, 0.6028339844552987]}
    motion: {type: static}
  - id: "static_256"
    shape: {type: sphere, radius: 0.9352310590959159}
    pose: {position: [9.944678306455653, -9.217601139711512, 5.36998317585541], orientation_wxyz: [-0.4132242139550321, -0.5614662313508465, 0.5328002307561975, -0.4797138044293349]}
    motion: {type: static}
  - id: "static_257"
    shape: {type: sphere, radius: 1.0399266359951418}
    pose: {position: [21.812473817928588, -2.141668191898038, 0.38711805261086085], orientation_wxyz: [0.03000700432506891, 0.42654594640848814, -0.9025386523917446, -0.050814527773226]}
    motion: {type: static}
  - id: "static_258"
    shape: {type: sphere, radius: 1.151609911870902}
    pose: {position: [45.952831755247956, 0.7567298073772211, 6.616407859795265], orientation_wxyz: [0.576838073530457, 0.2521370325932375, -0.25378452032888327, 0.7343556161439676]}
    motion: {type: static}
  - id: "static_259"
    shape: {type: sphere, radius: 1.184707816365633}
    pose: {position: [39.562261913302486, -1.8292580591663636, 1.3678979810130232], orientation_wxyz: [0.3872472344088029, 0.6610236107707088, 0.3674476760356723, -0.5273230232242585]}
    motion: {type: static}
  - id: "static_260"
    shape: {type: sphere, radius: 1.2531900874986692}
    pose: {position: [51.023451522434215, 2.286604848299973, 0.8094408062756175], orientation_wxyz: [0.5860418529544782, -0.20268421354483482, -0.7078057707469536, 0.33835639060420397]}
    motion: {type: static}
  - id: "static_261"
    shape: {type: sphere, radius: 0.503932655093662}
    pose: {position: [21.799855283436237, 6.219362865475233, 0.5301651387146034], orientation_wxyz: [-0.18566218948535454, 0.6858231804112325, 0.19832742106213472, 0.6751609812933276]}
    motion: {type: static}
  - id: "static_262"
    shape: {type: sphere, radius: 0.38508356494061585}
    pose: {position: [37.69999232083586, 9.525530960468082, 3.7630498861920634], orientation_wxyz: [0.5965920319299021, 0.2885516682040332, -0.10375206895895636, 0.7416544953016574]}
    motion: {type: static}
  - id: "static_263"
    shape: {type: sphere, radius: 0.08689887904156651}
    pose: {position: [59.606314605348075, 5.645183450233365, 7.890172478738851], orientation_wxyz: [0.5344273397996733, 0.4856190848460189, -0.5238120631092152, 0.45186551699507577]}
    motion: {type: static}
  - id: "static_264"
    shape: {type: sphere, radius: 0.978053390553107}
    pose: {position: [54.117059780486095, 4.834072323365341, 7.525385840675646], orientation_wxyz: [0.3328570482028441, -0.4518427343286563, -0.43928482620966497, -0.7014792729354427]}
    motion: {type: static}
  - id: "static_265"
    shape: {type: sphere, radius: 1.3811088025833593}
    pose: {position: [47.83342185554602, 8.199052555191589, 0.23001827608983838], orientation_wxyz: [0.6747056092693071, 0.3714468279845706, 0.5170142453355625, -0.3734914522727829]}
    motion: {type: static}
  - id: "static_266"
    shape: {type: sphere, radius: 0.6449845034823738}
    pose: {position: [12.509923594121597, 7.767876291663246, 1.5950055834746457], orientation_wxyz: [0.2190709726795427, -0.12823780155036138, 0.6877968658145551, -0.6800723833228667]}
    motion: {type: static}
  - id: "static_267"
    shape: {type: sphere, radius: 0.5143433789039444}
    pose: {position: [29.76590030152493, 9.084586401496153, 7.242875944489892], orientation_wxyz: [0.44971026707349887, -0.44502719879135205, -0.16602134059327672, -0.7564049064437749]}
    motion: {type: static}
  - id: "static_268"
    shape: {type: sphere, radius: 0.40909143087787503}
    pose: {position: [44.71301061145097, 9.08800923687491, 1.9914891330426188], orientation_wxyz: [0.8813732668218232, -0.15649680385678985, 0.046871303588631896, -0.44327530476481425]}
    motion: {type: static}
  - id: "static_269"
    shape: {type: sphere, radius: 0.35171919074355085}
    pose: {position: [22.201104039471396, -9.03830819938757, 2.414283583726217], orientation_wxyz: [0.7371753947565864, 0.5764100275436775, 0.23807521872434964, 0.26008480874884055]}
    motion: {type: static}
  - id: "static_270"
    shape: {type: sphere, radius: 0.09901294874964812}
    pose: {position: [17.084816830465815, -2.951065879536932, 7.685982719879487], orientation_wxyz: [0.5994924874018676, -0.25746247422602936, 0.5403643456405971, 0.5313456557407259]}
    motion: {type: static}
  - id: "static_271"
    shape: {type: sphere, radius: 0.5595987255635458}
    pose: {position: [48.60504223861497, 8.650095257120405, 7.137860834311258], orientation_wxyz: [0.6849122330410033, -0.04164885104736654, 0.7244829043054956, 0.06546088607935871]}
    motion: {type: static}
  - id: "static_272"
    shape: {type: sphere, radius: 0.0531289960955816}
    pose: {position: [27.14374616246978, 9.760749720338168, 9.724534946861633], orientation_wxyz: [0.41238724812740013, -0.16717381894190245, 0.27678078937871453, -0.8516936459039635]}
    motion: {type: static}
  - id: "static_273"
    shape: {type: sphere, radius: 0.8632903770400634}
    pose: {position: [26.529445242294642, 6.1240440787126325, 3.6971963275506226], orientation_wxyz: [0.15034225832966674, 0.9305043788118721, 0.28215990269744495, -0.17873051133490467]}
    motion: {type: static}
  - id: "static_274"
    shape: {type: sphere, radius: 0.7691313770958624}
    pose: {position: [47.93898575116673, -2.8877379372751966, 7.329471093625103], orientation_wxyz: [-0.3505645549034573, 0.6318469107408329, -0.39146108088257014, -0.5697650361217833]}
    motion: {type: static}
  - id: "static_275"
    shape: {type: sphere, radius: 1.354230317542347}
    pose: {position: [59.60039303807173, -8.620595405702545, 6.736790579784762], orientation_wxyz: [0.3774717489610183, -0.8584321100670805, 0.2557245774891067, -0.2349773002017596]}
    motion: {type: static}
  - id: "static_276"
    shape: {type: sphere, radius: 0.6877269908864239}
    pose: {position: [58.10587983096367, -4.1194302257703725, 6.296608581368122], orientation_wxyz: [0.23992876048329118, 0.28734922633856563, -0.5965329112948361, -0.7099387986000529]}
    motion: {type: static}
  - id: "static_277"
    shape: {type: sphere, radius: 0.14592571882635041}
    pose: {position: [45.06617648177079, 4.265397119370542, 6.369007136295114], orientation_wxyz: [0.22668539099676316, -0.8068350748024173, -0.43244376772742615, 0.3326007867262646]}
    motion: {type: static}
  - id: "static_278"
    shape: {type: sphere, radius: 0.9784875853321143}
    pose: {position: [8.383202801062971, -9.341461451764278, 8.050114689880898], orientation_wxyz: [0.3027280117526124, -0.8470335857029672, -0.40090709069611274, 0.17367602085798475]}
    motion: {type: static}
  - id: "static_279"
    shape: {type: sphere, radius: 1.1906310610539}
    pose: {position: [19.18051245520576, -6.6306805990092155, 8.151095911314451], orientation_wxyz: [0.2118797622734676, -0.6872637794494653, 0.19481970919283464, 0.6669488321496596]}
    motion: {type: static}
  - id: "static_280"
    shape: {type: sphere, radius: 1.022266903243537}
    pose: {position: [50.69782253904345, 4.252569119235625, 2.6877827288832066], orientation_wxyz: [-0.039286402224137096, -0.6992692730491769, 0.6469164623787717, -0.3016258494772862]}
    motion: {type: static}
  - id: "static_281"
    shape: {type: sphere, radius: 0.8043250140342784}
    pose: {position: [48.88671051265181, 9.09805703864474, 5.932703654748823], orientation_wxyz: [0.6074103728996987, 0.5317393073903492, 0.32589861569320433, -0.4920325600599356]}
    motion: {type: static}
  - id: "static_282"
    shape: {type: sphere, radius: 1.0290445713346006}
    pose: {position: [41.6683668496069, 7.034545358112844, 8.556695262190283], orientation_wxyz: [-0.007644921476925359, 0.43765618976618326, -0.6459135447214637, -0.6254552801602302]}
    motion: {type: static}
  - id: "static_283"
    shape: {type: sphere, radius: 0.2655374467182991}
    pose: {position: [36.85633814375518, 5.707678696260798, 1.0782387782520486], orientation_wxyz: [0.49462178186090566, 0.631927199739187, 0.2667176073591562, -0.5337405971660198]}
    motion: {type: static}
  - id: "static_284"
    shape: {type: sphere, radius: 1.362732878175392}
    pose: {position: [8.413861841947675, 7.083326485346348, 8.386294666452406], orientation_wxyz: [0.025847843017779315, -0.14511738902473917, 0.9135717922040258, -0.37902429065047416]}
    motion: {type: static}
  - id: "static_285"
    shape: {type: sphere, radius: 1.0375265356666126}
    pose: {position: [45.668445666738315, 1.1128673300554865, 4.678972240200265], orientation_wxyz: [0.7119572333583707, -0.43722532305556394, 0.18344764610255143, -0.5179747830609955]}
    motion: {type: static}
  - id: "static_286"
    shape: {type: sphere, radius: 0.6593595276464131}
    pose: {position: [29.455173611446533, -8.22239085950076, 1.9039574922699176], orientation_wxyz: [0.6132756735121029, -0.48712622304028697, -0.14132589752959324, -0.6054981269931694]}
    motion: {type: static}
  - id: "static_287"
    shape: {type: sphere, radius: 1.19306418980817}
    pose: {position: [37.351025416036286, 9.017437140213982, 2.165741809011197], orientation_wxyz: [0.5648612523552927, 0.5292046393525632, -0.17932695096414009, 0.607219943622769]}
    motion: {type: static}
  - id: "static_288"
    shape: {type: sphere, radius: 1.2337622588334374}
    pose: {position: [30.204987190078405, -5.001947659108916, 0.7347686358078998], orientation_wxyz: [0.4479610709167571, 0.5658896882451083, -0.28250527769682676, -0.6318943802206227]}
    motion: {type: static}
  - id: "static_289"
    shape: {type: sphere, radius: 0.47604413450801697}
    pose: {position: [17.383070509520092, 7.64331831226378, 1.8911253378930681], orientation_wxyz: [-0.07072395024055259, -0.014316314235878688, 0.9942182341550675, -0.0795189844166205]}
    motion: {type: static}
  - id: "static_290"
    shape: {type: sphere, radius: 1.2452596681962005}
    pose: {position: [26.119908277406708, -0.5654156778698134, 9.606323484317947], orientation_wxyz: [-0.13883243792776045, 0.41697933016152133, -0.4169891297489836, -0.7955965422676677]}
    motion: {type: static}
  - id: "static_291"
    shape: {type: sphere, radius: 0.5243975609300507}
    pose: {position: [4.666112619368244, 0.8456954910844079, 7.921880590906808], orientation_wxyz: [0.38756742364983787, -0.3276944606122189, -0.8614860114915102, -0.01580141177058278]}
    motion: {type: static}
  - id: "static_292"
    shape: {type: sphere, radius: 0.8315447627065866}
    pose: {position: [26.126919481561657, -1.1168139508434312, 7.904765999163676], orientation_wxyz: [-0.07347223512095963, -0.5980151324621219, 0.48342947237851286, -0.6350399020915725]}
    motion: {type: static}
  - id: "static_293"
    shape: {type: sphere, radius: 1.0778537042044651}
    pose: {position: [49.35680186507452, -1.3624953185762028, 6.234042558105601], orientation_wxyz: [0.9298797063248363, -0.2442302452075785, -0.2638568456627042, -0.07781313570349181]}
    motion: {type: static}
  - id: "static_294"
    shape: {type: sphere, radius: 1.3260693717121192}
    pose: {position: [33.44072577464366, 3.0788661624030222, 7.240607303466891], orientation_wxyz: [0.6351088164252399, -0.3603421077641442, -0.6711326534654719, -0.12795045182968212]}
    motion: {type: static}
  - id: "static_295"
    shape: {type: sphere, radius: 0.7725943968857837}
    pose: {position: [33.08324560456851, -5.131889559893093, 1.451659715475655], orientation_wxyz: [0.7772114386902521, -0.5717653283313581, -0.1714642099896343, -0.1990648476748062]}
    motion: {type: static}
  - id: "static_296"
    shape: {type: sphere, radius: 0.9788937190205417}
    pose: {position: [20.162492085676263, 5.7593698717533925, 2.30026823735044], orientation_wxyz: [0.20454032327323918, 0.7456271370257188, -0.12302655032333919, 0.6221478092878313]}
    motion: {type: static}
  - id: "static_297"
    shape: {type: sphere, radius: 0.9789012506716345}
    pose: {position: [35.656053721780076, -0.3439603674941445, 6.414206858909988], orientation_wxyz: [0.7922948964730432, 0.3330819014876688, 0.49840385370671314, 0.11366108628033617]}
    motion: {type: static}
  - id: "static_298"
    shape: {type: sphere, radius: 0.6605652600285552}
    pose: {position: [51.94345940760213, 3.9409932176167644, 5.809505034581034], orientation_wxyz: [-0.19939827273532132, 0.6508677014291712, 0.23215907868696273, 0.6947760259606676]}
    motion: {type: static}
  - id: "static_299"
    shape: {type: sphere, radius: 1.3472184323274623}
    pose: {position: [37.40214323200574, -8.22224864783955, 1.7858933475322714], orientation_wxyz: [0.61691667622736, 0.32043904779429166, -0.7095337527339175, 0.11530171279126022]}
    motion: {type: static}
  - id: "static_300"
    shape: {type: sphere, radius: 0.6277836915228012}
    pose: {position: [48.12188832590832, -1.5031962214826144, 2.058323669327813], orientation_wxyz: [0.4155130422446223, -0.8345445964323668, -0.0007396507357152748, -0.36177849743585644]}
    motion: {type: static}
  - id: "static_301"
    shape: {type: sphere, radius: 0.7840434074479355}
    pose: {position: [57.94918138938026, -8.694032703511853, 1.4337463470247236], orientation_wxyz: [0.45040626014662855, 0.38819326855066977, 0.021165514351201203, 0.8037364045972563]}
    motion: {type: static}
  - id: "static_302"
    shape: {type: sphere, radius: 0.8824179279612077}
    pose: {position: [32.07811978611211, 7.452372703319739, 7.185930844309171], orientation_wxyz: [0.6818338601760537, 0.28488887728048007, 0.6001502863939253, -0.30620344292737595]}
    motion: {type: static}
  - id: "static_303"
    shape: {type: sphere, radius: 0.13454287596011083}
    pose: {position: [31.882253090358425, -7.607072608655696, 9.634419864180456], orientation_wxyz: [0.3835214702359779, -0.1421271378643158, 0.4150626825295511, -0.8126709839300925]}
    motion: {type: static}
  - id: "static_304"
    shape: {type: sphere, radius: 1.0689504134801557}
    pose: {position: [39.39550528303148, -8.366823845464545, 4.571477441130893], orientation_wxyz: [0.435346740208048, 0.5235130982751327, 0.2421121433118293, -0.6912228018414539]}
    motion: {type: static}
  - id: "static_305"
    shape: {type: sphere, radius: 1.4968548618067374}
    pose: {position: [33.15277076515784, -7.272071309620804, 7.274485699183728], orientation_wxyz: [0.34693246155158786, -0.33921963522551224, 0.4929217496783381, -0.7222160721648835]}
    motion: {type: static}
  - id: "static_306"
    shape: {type: sphere, radius: 1.394656605924472}
    pose: {position: [9.77708241873855, -6.695064444836891, 5.491988003805746], orientation_wxyz: [0.7265805313262944, 0.49586451973940143, 0.4690828411092882, -0.07848820126650027]}
    motion: {type: static}
  - id: "static_307"
    shape: {type: sphere, radius: 0.7895886718804325}
    pose: {position: [48.69990943710474, -2.8566202414130393, 4.5860647780915444], orientation_wxyz: [0.5042499030824483, -0.34666103585534985, -0.25709472292725827, -0.7479708984338855]}
    motion: {type: static}
  - id: "static_308"
    shape: {type: sphere, radius: 0.4266825845803048}
    pose: {position: [28.86154170820822, 7.05792475765962, 2.470794807354142], orientation_wxyz: [0.6370375585569539, -0.009591117933901327, 0.6020917470025509, 0.4812241552914713]}
    motion: {type: static}
  - id: "static_309"
    shape: {type: sphere, radius: 1.025669929637523}
    pose: {position: [15.65747853302755, 8.800108820159473, 8.269824911711366], orientation_wxyz: [0.15139859270941664, 0.7355584972794031, 0.15728413993497137, -0.6413219647966151]}
    motion: {type: static}
  - id: "static_310"
    shape: {type: sphere, radius: 1.4971177387068555}
    pose: {position: [4.464488048242307, 0.02611503597692888, 6.076969766233651], orientation_wxyz: [0.2788540801359947, 0.05921517277918008, -0.7101107534833004, 0.6437986355154999]}
    motion: {type: static}
  - id: "static_311"
    shape: {type: sphere, radius: 0.7042459657368985}
    pose: {position: [11.772033108624678, 5.9966204437642965, 6.857785196758538], orientation_wxyz: [0.03949662272794334, -0.10041642020083612, -0.16140055652554894, 0.9809721809003449]}
    motion: {type: static}
  - id: "static_312"
    shape: {type: sphere, radius: 0.5017713257554003}
    pose: {position: [25.059577190231348, -8.347302049989796, 8.04637253998841], orientation_wxyz: [0.2552005781779798, -0.682354365719509, -0.26194536131987706, -0.6329690451863744]}
    motion: {type: static}
  - id: "static_313"
    shape: {type: sphere, radius: 0.7071039289084655}
    pose: {position: [12.267054900028425, -8.531294547011521, 9.257300049354864], orientation_wxyz: [-0.6282146179532899, -0.16979936054470726, -0.7446360599879805, 0.14843082265482127]}
    motion: {type: static}
  - id: "static_314"
    shape: {type: sphere, radius: 0.6124092465318693}
    pose: {position: [46.42031255825033, -9.365669316729772, 0.6715513881818169], orientation_wxyz: [0.6552113680869381, -0.05959270346880391, -0.6589213809864364, 0.36464967640442186]}
    motion: {type: static}
  - id: "static_315"
    shape: {type: sphere, radius: 1.4568096333086116}
    pose: {position: [43.92551674145178, -5.24294559461, 2.2494142395242713], orientation_wxyz: [0.33756492445722225, -0.5069997137991944, -0.3683834038401771, -0.7023495424351395]}
    motion: {type: static}
  - id: "static_316"
    shape: {type: sphere, radius: 1.1546072616766978}
    pose: {position: [57.271725318837056, 0.8049484396670543, 1.4488694149448311], orientation_wxyz: [-0.06250751423568723, -0.3858146966839521, -0.3160991550413197, 0.8644773881767581]}
    motion: {type: static}
  - id: "static_317"
    shape: {type: sphere, radius: 0.31731847983350886}
    pose: {position: [56.5214760055239, -5.5516462192969644, 5.561376668684871], orientation_wxyz: [0.43885864847415973, 0.26248088914181195, 0.8562547789019668, -0.07303850424469037]}
    motion: {type: static}
  - id: "static_318"
    shape: {type: sphere, radius: 1.4875851403511064}
    pose: {position: [44.599373293041054, -2.487976460799219, 4.833496717819865], orientation_wxyz: [0.8709261294731186, 0.36448272061762593, -0.04565563500219537, -0.3264285317871166]}
    motion: {type: static}
  - id: "static_319"
    shape: {type: sphere, radius: 1.419911602431369}
    pose: {position: [12.668805157105538, 1.7836014067486676, 9.405008431379771], orientation_wxyz: [-0.46254890001871746, -0.25270066235380034, 0.7634448691064216, -0.3732865148548816]}
    motion: {type: static}
  - id: "static_320"
    shape: {type: sphere, radius: 0.6230179720852108}
    pose: {position: [42.48869307967637, 7.9024771787349835, 2.779806723840289], orientation_wxyz: [0.9557149448832257, -0.15159531737463663, -0.12141618739699145, -0.22110159048481468]}
    motion: {type: static}
  - id: "static_321"
    shape: {type: sphere, radius: 0.4599806915137037}
    pose: {position: [43.366922532782944, 6.484123111563775, 3.4489440254699644], orientation_wxyz: [0.029433973842107358, -0.7713713970761369, -0.5178477519733543, 0.36871874746588906]}
    motion: {type: static}
  - id: "static_322"
    shape: {type: sphere, radius: 1.366469948046908}
    pose: {position: [29.82889548531322, -1.3354267465305796, 8.00855724716469], orientation_wxyz: [0.35812167969144554, 0.7774844007595039, -0.34200543916958426, 0.3876843415577066]}
    motion: {type: static}
  - id: "static_323"
    shape: {type: sphere, radius: 1.3812837392891293}
    pose: {position: [11.435831657466746, -0.3072187317957642, 5.85764074072859], orientation_wxyz: [-0.048406304253317045, 0.4074920088460069, 0.4862355696696087, 0.7714804360599511]}
    motion: {type: static}
  - id: "static_324"
    shape: {type: sphere, radius: 1.4835322414672718}
    pose: {position: [19.20961471545969, 7.177364346800964, 2.1136336223050636], orientation_wxyz: [0.7250368928469227, -0.1333832073842845, -0.6411390455721431, -0.2132396497877503]}
    motion: {type: static}
  - id: "static_325"
    shape: {type: sphere, radius: 1.2231540595703396}
    pose: {position: [11.987233291143887, -9.198936354266493, 1.339154912917756], orientation_wxyz: [0.6744930146417434, 0.32758133928148686, 0.594828855678108, -0.2897037656067194]}
    motion: {type: static}
  - id: "static_326"
    shape: {type: sphere, radius: 0.604432306346235}
    pose: {position: [46.5456230721348, -5.218682789959564, 8.812463674157678], orientation_wxyz: [0.571320168057831, -0.6924366153947545, 0.08680042001772811, 0.43196120927205306]}
    motion: {type: static}
  - id: "static_327"
    shape: {type: sphere, radius: 0.3750417478873621}
    pose: {position: [47.03267612137423, 3.2685860857750075, 1.0482211132544217], orientation_wxyz: [0.9507957683748642, 0.2224307673618671, 0.14406145597537395, -0.16049379263235689]}
    motion: {type: static}
  - id: "static_328"
    shape: {type: sphere, radius: 0.8087627057970069}
    pose: {position: [5.451772367636513, 3.0341470931377863, 7.639564909686541], orientation_wxyz: [0.4377910651090447, -0.3149734702892224, -0.617066153873545, 0.5730271006404173]}
    motion: {type: static}
  - id: "static_329"
    shape: {type: sphere, radius: 0.9663054012393509}
    pose: {position: [52.642121142619764, -4.234849188922758, 7.541137630796271], orientation_wxyz: [-0.17578827853766785, 0.6494460569363539, -0.6030724817149644, -0.4285112391253457]}
    motion: {type: static}
  - id: "static_330"
    shape: {type: sphere, radius: 0.186327164360078}
    pose: {position: [51.44285758846027, 4.584298788750637, 2.543584634544204], orientation_wxyz: [0.520348967880651, -0.5788691589452525, 0.4802065849668137, 0.40441202282086997]}
    motion: {type: static}
  - id: "static_331"
    shape: {type: sphere, radius: 0.13400892600020975}
    pose: {position: [18.230275155029492, -6.143257824664938, 0.5942975983660204], orientation_wxyz: [-0.45576964393597397, -0.45049599544713337, 0.6627007781128792, -0.3874984754049443]}
    motion: {type: static}
  - id: "static_332"
    shape: {type: sphere, radius: 0.7897782296149835}
    pose: {position: [43.57702685256457, -8.888203901930513, 5.684245129016613], orientation_wxyz: [0.5618958491395156, -0.6721769182416099, -0.08217567511583557, -0.4750772607926542]}
    motion: {type: static}
  - id: "static_333"
    shape: {type: sphere, radius: 1.1714182417935994}
    pose: {position: [53.555286082471035, -0.7534299901074899, 4.976456414379529], orientation_wxyz: [0.7053310060010852, -0.049956470520342355, 0.7008448397011244, 0.093962937858247]}
    motion: {type: static}
  - id: "static_334"
    shape: {type: sphere, radius: 1.0514295352975083}
    pose: {position: [32.88579825863896, -6.47150592421313, 0.3519590045856025], orientation_wxyz: [0.6711592043637258, 0.5446697849011969, 0.4965855412308611, -0.07926504938487844]}
    motion: {type: static}
  - id: "static_335"
    shape: {type: sphere, radius: 1.219344640193792}
    pose: {position: [18.08448513618882, 2.5173963491987195, 1.3977761947712697], orientation_wxyz: [0.4573400685733938, -0.24980154214947248, 0.8510778808974021, 0.06407567295172392]}
    motion: {type: static}
  - id: "static_336"
    shape: {type: sphere, radius: 1.4471308543951469}
    pose: {position: [15.413749379168973, 3.640352781654032, 3.9804379105587873], orientation_wxyz: [-0.27056994097924025, -0.4074329115555618, 0.690013439945919, -0.5335464200178348]}
    motion: {type: static}
  - id: "static_337"
    shape: {type: sphere, radius: 1.199128721052678}
    pose: {position: [48.29862626725638, 5.343985319821364, 0.37400949645092774], orientation_wxyz: [0.4878895559094697, 0.05114618028664533, -0.6608218906357254, -0.5680336947164066]}
    motion: {type: static}
  - id: "static_338"
    shape: {type: sphere, radius: 0.09878222037475803}
    pose: {position: [2.4875001788309525, 4.6767637228240275, 4.170777793442914], orientation_wxyz: [0.09253320027110046, -0.7322416774890493, -0.06068432345286601, -0.6719948998933545]}
    motion: {type: static}
  - id: "static_339"
    shape: {type: sphere, radius: 0.2766659615948093}
    pose: {position: [29.87975883378177, 6.709779711506599, 3.3266248227718673], orientation_wxyz: [-0.03695258113243444, -0.08833109960594879, 0.8579697962262158, -0.5046978822559102]}
    motion: {type: static}
  - id: "static_340"
    shape: {type: sphere, radius: 0.8728424265694434}
    pose: {position: [2.8888695611927995, -8.70060533047419, 3.9736028974457236], orientation_wxyz: [0.5442084305905693, 0.2285518956520856, 0.1629465377419069, 0.7906008100842755]}
    motion: {type: static}
  - id: "static_341"
    shape: {type: sphere, radius: 0.9197003922390599}
    pose: {position: [0.8576276586472553, -4.245757490489234, 3.1842264882922056], orientation_wxyz: [0.5335308061359529, -0.4778655422986282, 0.6176913154053238, -0.3247257939560681]}
    motion: {type: static}
  - id: "static_342"
    shape: {type: sphere, radius: 1.0839287922568754}
    pose: {position: [14.950322525235224, 7.01962724444061, 6.586196876998494], orientation_wxyz: [0.7280379704017333, 0.3161344549524448, -0.5878507667089115, 0.15636878245030375]}
    motion: {type: static}
  - id: "static_343"
    shape: {type: sphere, radius: 0.1578019562535572}
    pose: {position: [38.35035141213814, 8.190572777741309, 9.352135002794764], orientation_wxyz: [0.901922027486994, -0.1758624385460862, -0.3576115282157797, -0.16650241418534611]}
    motion: {type: static}
  - id: "static_344"
    shape: {type: sphere, radius: 1.1979141491119836}
    pose: {position: [2.0894422426120873, -1.5332447346909888, 1.236079968072219], orientation_wxyz: [0.44782357769380843, 0.10166913778710673, 0.18006520282303978, -0.8698815737877433]}
    motion: {type: static}
  - id: "static_345"
    shape: {type: sphere, radius: 0.7073950165002422}
    pose: {position: [32.90390613696578, -8.626974782186313, 7.273849433147829], orientation_wxyz: [0.8960570199797123, -0.3550642538404311, -0.26571979331355006, 0.020104328668713298]}
    motion: {type: static}
  - id: "static_346"
    shape: {type: sphere, radius: 0.15299305063518723}
    pose: {position: [9.887209616436918, 9.707760672340594, 0.7470666065641218], orientation_wxyz: [0.652302868763934, 0.12949762284661842, -0.702960080754822, -0.25214769073816845]}
    motion: {type: static}
  - id: "static_347"
    shape: {type: sphere, radius: 1.0889673805659532}
    pose: {position: [59.16070798290989, 2.9776931143778, 7.110789875922331], orientation_wxyz: [0.33823896086771477, 0.43079132437031437, -0.13457209588276967, 0.8257745401791691]}
    motion: {type: static}
  - id: "static_348"
    shape: {type: sphere, radius: 0.6506763424748258}
    pose: {position: [43.485461655437724, -8.944699573862945, 5.699680211445019], orientation_wxyz: [0.6255319924750091, -0.1649154723840783, 0.6694050520844607, 0.3652526380498599]}
    motion: {type: static}
  - id: "static_349"
    shape: {type: sphere, radius: 1.3369326120077276}
    pose: {position: [5.339524670168176, -3.620071490655958, 2.8313264714893527], orientation_wxyz: [0.30697670183101144, -0.481017993649975, 0.37999599968665704, -0.7280041445898815]}
    motion: {type: static}
  - id: "static_350"
    shape: {type: sphere, radius: 1.362258238584654}
    pose: {position: [17.27532916125525, -0.5498803127942296, 1.0095475859202352], orientation_wxyz: [0.9536166950843963, 0.056249702157196886, 0.12249137226995968, 0.26915986621887444]}
    motion: {type: static}
  - id: "static_351"
    shape: {type: sphere, radius: 0.4659983792641237}
    pose: {position: [46.8777607853358, 8.772919218461006, 1.208819916172239], orientation_wxyz: [0.34851985600882196, 0.023444820790585907, -0.8577940560944427, 0.37705915673105095]}
    motion: {type: static}
  - id: "static_352"
    shape: {type: sphere, radius: 0.8685564598057421}
    pose: {position: [56.54500500942662, -8.990790379097573, 4.151387343537582], orientation_wxyz: [0.6074341241896704, -0.1390185259014389, 0.07154975186765042, -0.7788313471052616]}
    motion: {type: static}
  - id: "static_353"
    shape: {type: sphere, radius: 1.4296781136528895}
    pose: {position: [51.165307342254664, -5.889947302139875, 2.8248080928984685], orientation_wxyz: [0.8938224655218442, 0.06848498907787207, -0.33028161629995667, 0.29547463568594784]}
    motion: {type: static}
  - id: "static_354"
    shape: {type: sphere, radius: 1.4336830664964644}
    pose: {position: [36.07737809748594, -7.349476306614717, 4.404201532681645], orientation_wxyz: [-0.09444136048335838, 0.707894213188354, 0.26090590170066863, 0.6495342352965351]}
    motion: {type: static}
  - id: "static_355"
    shape: {type: sphere, radius: 0.4241371847326572}
    pose: {position: [30.033236684810692, -5.22340465915037, 5.891842319330402], orientation_wxyz: [0.7023560109181595, 0.09479789599877175, -0.36951284667426826, 0.6009739170579828]}
    motion: {type: static}
  - id: "static_356"
    shape: {type: sphere, radius: 0.7771431647346815}
    pose: {position: [0.005539810794543687, 2.2982197707269627, 7.890995423587817], orientation_wxyz: [0.8691614482304237, 0.4431567667926624, -0.16670408006199855, -0.1427592611585983]}
    motion: {type: static}
  - id: "static_357"
    shape: {type: sphere, radius: 0.6749708970853017}
    pose: {position: [16.631379542663932, -1.247662692965923, 6.442841141629603], orientation_wxyz: [0.46005650000110254, -0.6709338254507636, 0.5289491210029551, 0.24167880764134206]}
    motion: {type: static}
  - id: "static_358"
    shape: {type: sphere, radius: 0.2846592159068691}
    pose: {position: [22.787087575918804, -0.5620575820643516, 1.639863966938876], orientation_wxyz: [0.36238027498085396, -0.30810353657939404, -0.41249501066611743, -0.7769173786366412]}
    motion: {type: static}
  - id: "static_359"
    shape: {type: sphere, radius: 0.31864747313103614}
    pose: {position: [11.230466366842807, 4.732945677722945, 2.995800182617796], orientation_wxyz: [0.4323108604261717, -0.5655049055798065, 0.3584113831096168, -0.604030464612679]}
    motion: {type: static}
  - id: "static_360"
    shape: {type: sphere, radius: 0.12244503887881916}
    pose: {position: [22.59989713957085, -8.467958949037692, 2.1574077065876107], orientation_wxyz: [0.46854313780729206, 0.09707486317526355, 0.3633109124115739, -0.7994053914478376]}
    motion: {type: static}
  - id: "static_361"
    shape: {type: sphere, radius: 0.7934680304569465}
    pose: {position: [31.14589771790242, 0.6916914752941867, 5.505115571664302], orientation_wxyz: [0.38465477560331995, -0.42399520892048936, -0.5273974110651933, -0.6277903608847156]}
    motion: {type: static}
  - id: "static_362"
    shape: {type: sphere, radius: 0.5585732224236779}
    pose: {position: [37.84261350591806, -7.173006658350425, 9.75997125966861], orientation_wxyz: [0.25503257833915294, -0.7574946072374041, 0.21787150717483164, -0.5600824138939748]}
    motion: {type: static}
  - id: "static_363"
    shape: {type: sphere, radius: 0.37717782380765075}
    pose: {position: [29.711731258238782, 7.072287501003419, 4.678033563175667], orientation_wxyz: [0.20626380794882737, 0.9670044687943057, 0.09705344112457999, 0.11374633369111148]}
    motion: {type: static}
  - id: "static_364"
    shape: {type: sphere, radius: 0.4496576650597052}
    pose: {position: [24.32185788457711, -1.4098221455163475, 2.480104210758789], orientation_wxyz: [0.18738243077629743, -0.9624346865152025, -0.11719783967849098, -0.15770848171054308]}
    motion: {type: static}
  - id: "static_365"
    shape: {type: sphere, radius: 0.42526564644128845}
    pose: {position: [17.8625308813982, 8.064353274861645, 3.1626199620552295], orientation_wxyz: [0.27423571637611466, 0.5345086407089901, -0.7926293181129845, -0.10408673757425693]}
    motion: {type: static}
  - id: "static_366"
    shape: {type: sphere, radius: 0.8890085949169186}
    pose: {position: [1.8731192105720607, -3.5512168151285533, 3.705526853267621], orientation_wxyz: [0.9284147439259638, 0.0889552279569096, -0.20317232588178666, -0.2980839423313612]}
    motion: {type: static}
  - id: "static_367"
    shape: {type: sphere, radius: 0.1772909156199528}
    pose: {position: [34.06195806438806, 3.2735755311910992, 7.413607383767423], orientation_wxyz: [0.3661385445310634, -0.560620850473448, -0.37334649555421384, -0.6420741565274916]}
    motion: {type: static}
  - id: "static_368"
    shape: {type: sphere, radius: 0.9506734661640193}
    pose: {position: [6.3739739919238385, 9.703113468611736, 8.286686664940442], orientation_wxyz: [0.30208042117165296, 0.8524279780520704, 0.1820427836759856, -0.38597200195132547]}
    motion: {type: static}
  - id: "static_369"
    shape: {type: sphere, radius: 1.4831059320593012}
    pose: {position: [44.930975392189374, 7.262924461898571, 6.072141878024152], orientation_wxyz: [-0.21129722775971368, 0.28430376641314725, 0.8995039129915866, 0.2557685681571967]}
    motion: {type: static}
  - id: "static_370"
    shape: {type: sphere, radius: 0.49085352928257664}
    pose: {position: [9.897407043100621, 2.5918264289007436, 5.838818292165923], orientation_wxyz: [0.1306874460200177, -0.6955012309745272, 0.08277582612258932, -0.701674420066319]}
    motion: {type: static}
  - id: "static_371"
    shape: {type: sphere, radius: 0.8073907775295978}
    pose: {position: [18.146688572839274, -2.705922470986552, 9.791731000393277], orientation_wxyz: [0.09712949722735453, -0.9247739508225735, 0.3408803514433265, 0.13841815866512494]}
    motion: {type: static}
  - id: "static_372"
    shape: {type: sphere, radius: 1.369117201442072}
    pose: {position: [25.503338357379516, 9.163109316893294, 0.8436080182678285], orientation_wxyz: [0.9593867030403381, 0.2654511510631141, 0.03912625433650669, 0.08707454651190005]}
    motion: {type: static}
  - id: "static_373"
    shape: {type: sphere, radius: 0.5725494331315616}
    pose: {position: [27.54025119347578, -1.2247070697598375, 2.2113396116906525], orientation_wxyz: [0.5877962746392561, -0.6879537501696553, 0.3819046767403703, -0.18805317075644545]}
    motion: {type: static}
  - id: "static_374"
    shape: {type: sphere, radius: 0.9438576548210589}
    pose: {position: [58.71967984864106, -3.058238296769855, 6.269739193052471], orientation_wxyz: [0.6099889113169941, -0.15845862205611133, -0.7026270660482722, -0.3303325585266818]}
    motion: {type: static}
  - id: "static_375"
    shape: {type: sphere, radius: 0.6727748186634777}
    pose: {position: [10.133222560263494, -4.389675999739017, 7.847865334455627], orientation_wxyz: [0.13560363601128939, 0.6807647144514654, 0.1176028697001067, 0.7101694322460184]}
    motion: {type: static}
  - id: "static_376"
    shape: {type: sphere, radius: 0.1956756291336723}
    pose: {position: [15.419915649145839, -9.041912963576973, 7.800516704335196], orientation_wxyz: [0.11629561148049145, 0.949692900599023, 0.12882559623536907, 0.260696549760051]}
    motion: {type: static}
  - id: "static_377"
    shape: {type: sphere, radius: 1.3754325640718434}
    pose: {position: [51.0899108429246, 4.8764737266125096, 4.142008042873671], orientation_wxyz: [-0.07727867806717173, 0.6393411061701914, 0.7050842717297774, 0.2968621323721772]}
    motion: {type: static}
  - id: "static_378"
    shape: {type: sphere, radius: 0.8018110608091854}
    pose: {position: [6.622045673404462, 2.17338731426125, 4.965795193523855], orientation_wxyz: [0.08094313267728617, -0.5581611317210102, 0.05955070610911961, 0.8236249593778795]}
    motion: {type: static}
  - id: "static_379"
    shape: {type: sphere, radius: 0.40354318191406896}
    pose: {position: [53.89145007107784, 2.1849831756607614, 6.78864492782523], orientation_wxyz: [0.6173537947457496, 0.36065988961058787, -0.4357783732797953, 0.5467137692803402]}
    motion: {type: static}
  - id: "static_380"
    shape: {type: sphere, radius: 0.9359062991482171}
    pose: {position: [31.383231037905222, 5.8810039961310405, 2.928343435997519], orientation_wxyz: [0.5456185906472789, 0.0249757135144352, 0.17899323308010257, -0.8183141143754359]}
    motion: {type: static}
  - id: "static_381"
    shape: {type: sphere, radius: 0.5548367592660255}
    pose: {position: [17.09112989489557, 9.869306486630403, 7.196914578764703], orientation_wxyz: [0.14355288490784351, 0.2707658830134658, -0.12770910576256697, -0.9432755642631154]}
    motion: {type: static}
  - id: "static_382"
    shape: {type: sphere, radius: 1.091281081307319}
    pose: {position: [31.452606793852212, -4.493588016069969, 4.0530003040935645], orientation_wxyz: [0.07522470677398119, 0.6923053665030016, -0.05353742568594039, 0.715673296311128]}
    motion: {type: static}
  - id: "static_383"
    shape: {type: sphere, radius: 1.1627032745637786}
    pose: {position: [16.675822134857206, 9.592991514018706, 4.84240443921864], orientation_wxyz: [-0.08529783903299037, -0.7243530187458934, -0.1743791742433663, 0.6615352496127588]}
    motion: {type: static}
  - id: "static_384"
    shape: {type: sphere, radius: 1.499171425327088}
    pose: {position: [34.15812192090569, 8.854258727599149, 5.93352729417811], orientation_wxyz: [0.2673113736988253, 0.5980678358283287, -0.7405704723266471, 0.14971596026059814]}
    motion: {type: static}
  - id: "static_385"
    shape: {type: sphere, radius: 0.7982532285595807}
    pose: {position: [3.83097183343198, 4.093575004724313, 3.9894679529021326], orientation_wxyz: [0.7737536114624556, 0.16047996584167346, -0.6107393737093212, -0.05048709452333855]}
    motion: {type: static}
  - id: "static_386"
    shape: {type: sphere, radius: 0.7078526667375958}
    pose: {position: [38.87489083716958, -3.3626733911743045, 2.8338276975837626], orientation_wxyz: [0.5159861632825866, -0.49219807315623065, 0.7006531475167423, -0.0241764959638838]}
    motion: {type: static}
  - id: "static_387"
    shape: {type: sphere, radius: 0.26411339260854616}
    pose: {position: [1.335734253405929, -7.522055215199305, 6.5280606555667], orientation_wxyz: [0.5850741192257751, -0.3984483242882092, 0.44431211735920007, -0.5491028594461024]}
    motion: {type: static}
  - id: "static_388"
    shape: {type: sphere, radius: 0.6027231017066172}
    pose: {position: [6.2795684230968725, 8.348047738420664, 9.808821316464671], orientation_wxyz: [-0.07640357215674298, 0.7068886714673661, 0.565886125313468, 0.41742519508350423]}
    motion: {type: static}
  - id: "static_389"
    shape: {type: sphere, radius: 1.1859193816717295}
    pose: {position: [49.47277668063084, -5.161941880281569, 7.587305482061163], orientation_wxyz: [0.5647318187221154, -0.6447413298673722, -0.14909745171046307, -0.49310905525766824]}
    motion: {type: static}
  - id: "static_390"
    shape: {type: sphere, radius: 0.82624076944129}
    pose: {position: [12.919745674714079, 1.0825872124221991, 7.915826176325905], orientation_wxyz: [0.30890639750714743, -0.6273180678707785, 0.7081774604743066, 0.09763997018737451]}
    motion: {type: static}
  - id: "static_391"
    shape: {type: sphere, radius: 1.4832808643762552}
    pose: {position: [9.695541763193699, 4.427133497229438, 2.9131317484940245], orientation_wxyz: [-0.42491027814641535, -0.4352119050386443, -0.5994082345420436, 0.5203379878515122]}
    motion: {type: static}
  - id: "static_392"
    shape: {type: sphere, radius: 0.6204197670281698}
    pose: {position: [19.065848648239875, 1.4317918145893476, 3.3247633666256404], orientation_wxyz: [0.7606423670576568, -0.34367600273234344, 0.48339603339203663, -0.26389063924983813]}
    motion: {type: static}
  - id: "static_393"
    shape: {type: sphere, radius: 0.7553139384626433}
    pose: {position: [45.75820702111335, -6.217361832260611, 3.5969420634669302], orientation_wxyz: [0.7239847029425222, 0.30409088553798497, 0.06776891789573271, -0.6154528877218739]}
    motion: {type: static}
  - id: "static_394"
    shape: {type: sphere, radius: 0.5475241517207574}
    pose: {position: [10.306962285032315, 6.168060887606625, 2.143442345966884], orientation_wxyz: [0.14540267459332357, 0.13123864594110468, -0.9001966136942926, -0.3889479871730691]}
    motion: {type: static}
  - id: "static_395"
    shape: {type: sphere, radius: 0.9642657283068016}
    pose: {position: [55.87192340706019, 4.37981780898741, 3.720463852615369], orientation_wxyz: [0.17709044378765523, 0.14823806921417337, -0.9436213628041663, -0.23715643194809857]}
    motion: {type: static}
  - id: "static_396"
    shape: {type: sphere, radius: 0.40554651805799874}
    pose: {position: [8.530973084315086, 5.358314421111686, 7.3003076922730425], orientation_wxyz: [0.3723201872927028, -0.7740933997680173, 0.05202649473698148, -0.5093626708105945]}
    motion: {type: static}
  - id: "static_397"
    shape: {type: sphere, radius: 0.3062094950487097}
    pose: {position: [30.413589804816393, 5.82645090552454, 4.807304631223488], orientation_wxyz: [0.7926795091526112, -0.32999822267141815, 0.5092361352889124, 0.05864236795434705]}
    motion: {type: static}
  - id: "static_398"
    shape: {type: sphere, radius: 1.124095200576641}
    pose: {position: [33.14440951145729, 0.9823108636254574, 0.887662852521367], orientation_wxyz: [-0.18235335113484874, 0.5042878547097821, -0.3852192036330908, -0.7510307450926251]}
    motion: {type: static}
  - id: "static_399"
    shape: {type: sphere, radius: 1.082588498490913}
    pose: {position: [9.187673562373458, -2.830346089965456, 0.0030172246501347644], orientation_wxyz: [0.2329553216681896, 0.5872159461646081, 0.05886173064828146, -0.7729453715118317]}
    motion: {type: static}
  - id: "static_400"
    shape: {type: sphere, radius: 1.1026401348783383}
    pose: {position: [5.119141076300431, -6.108308005256573, 6.385235435011332], orientation_wxyz: [0.22390584532364433, -0.784843192528322, -0.5140792375955234, -0.2638368303422798]}
    motion: {type: static}
  - id: "static_401"
    shape: {type: sphere, radius: 1.0605817747423656}
    pose: {position: [17.025057779880605, 3.300569556496878, 9.086367559331807], orientation_wxyz: [0.5280928243064377, -0.8224757932915708, -0.10615458144166906, -0.18270945023286347]}
    motion: {type: static}
  - id: "static_402"
    shape: {type: sphere, radius: 0.43910323894299685}
    pose: {position: [18.752212809104346, -1.7707108550920747, 7.671432256605968], orientation_wxyz: [-0.39986124946248564, 0.3164020003585407, -0.7799476249397475, -0.36288077614866954]}
    motion: {type: static}
  - id: "static_403"
    shape: {type: sphere, radius: 0.7768022029842786}
    pose: {position: [10.153499153793899, 7.098277117462864, 9.985968136872902], orientation_wxyz: [0.43173244325870413, -0.7200719307059206, -0.07962214865783337, -0.5373674957516763]}
    motion: {type: static}
  - id: "static_404"
    shape: {type: sphere, radius: 1.2151935006552352}
    pose: {position: [9.929338787257434, 1.3192484113669973, 4.730662822758225], orientation_wxyz: [0.5728632012675048, -0.2895698399203767, -0.3334773648698636, -0.6904852696194796]}
    motion: {type: static}
  - id: "static_405"
    shape: {type: sphere, radius: 0.8026745639854751}
    pose: {position: [33.69323926663904, -7.562349096442443, 0.020949241993972745], orientation_wxyz: [0.014485975580666673, -0.221491485032557, -0.909386455124433, 0.3517782736408922]}
    motion: {type: static}
  - id: "static_406"
    shape: {type: sphere, radius: 1.0603203498742497}
    pose: {position: [34.5177249875447, -5.4202292638982215, 1.8900849061324054], orientation_wxyz: [-0.15842923453703914, -0.5304571901747372, -0.7256233854976072, 0.40863926567930475]}
    motion: {type: static}
  - id: "static_407"
    shape: {type: sphere, radius: 1.288873085716001}
    pose: {position: [20.166563368154996, 0.08880368453713672, 6.582805649720268], orientation_wxyz: [0.4842776836660816, -0.5118460270022368, 0.5851754649788736, 0.40132087527538246]}
    motion: {type: static}
  - id: "static_408"
    shape: {type: sphere, radius: 1.4354055426543253}
    pose: {position: [29.059601513869083, -2.0489059516727215, 0.2811459347571854], orientation_wxyz: [0.7524105444061651, -0.20167907105855432, -0.6270521326008386, -0.0030899780124323817]}
    motion: {type: static}
  - id: "static_409"
    shape: {type: sphere, radius: 1.2218839591126849}
    pose: {position: [35.520208714151956, 9.13908880500832, 7.026071640663755], orientation_wxyz: [0.30248942847393234, 0.8199256110359794, -0.4025633878271166, 0.27233225444288484]}
    motion: {type: static}
  - id: "static_410"
    shape: {type: sphere, radius: 0.6348976210172952}
    pose: {position: [10.064042226333507, -9.096703113989292, 6.679350986384449], orientation_wxyz: [0.9108523815424117, 0.05052260562306029, 0.031942089787444915, 0.40838108215193347]}
    motion: {type: static}
  - id: "static_411"
    shape: {type: sphere, radius: 0.8546628113308548}
    pose: {position: [9.91190949159996, -0.7613743941538686, 2.3030985663199344], orientation_wxyz: [0.15358926372782972, 0.07422169107923546, 0.6340954391072162, -0.7542045165234085]}
    motion: {type: static}
  - id: "static_412"
    shape: {type: sphere, radius: 0.4614951210454342}
    pose: {position: [50.074824932203995, 4.983316591108585, 8.295459704039144], orientation_wxyz: [0.23046768446920968, -0.4214068089534492, 0.8742248781969086, 0.07093525304580542]}
    motion: {type: static}
  - id: "static_413"
    shape: {type: sphere, radius: 0.24095282818067865}
    pose: {position: [0.5632453024803796, -0.06756391388815786, 8.80829343428935], orientation_wxyz: [0.42508370199576245, -0.18000040902717007, -0.6850952959553405, -0.5635140943290537]}
    motion: {type: static}
  - id: "static_414"
    shape: {type: sphere, radius: 0.25171082209611256}
    pose: {position: [24.861657937152046, -5.1871653984330335, 7.483051896467274], orientation_wxyz: [0.20056699545306902, -0.8652499330519469, -0.3270821971410067, -0.3226959404794887]}
    motion: {type: static}
  - id: "static_415"
    shape: {type: sphere, radius: 1.4116841887082308}
    pose: {position: [7.99767338471173, 1.4796715881704863, 5.864353418784598], orientation_wxyz: [0.5142841183572795, 0.2142466877142105, 0.5508842760235704, -0.6213989997086832]}
    motion: {type: static}
  - id: "static_416"
    shape: {type: sphere, radius: 0.12667767622469467}
    pose: {position: [50.24572745737004, 0.16142294767885979, 3.2609430111307547], orientation_wxyz: [0.6029467999654556, 0.5072431349845782, -0.5342861908134214, 0.30610100412856855]}
    motion: {type: static}
  - id: "static_417"
    shape: {type: sphere, radius: 0.5682915299496019}
    pose: {position: [35.20169409010769, 9.547023024941076, 1.9068873886874937], orientation_wxyz: [0.5185502258949748, -0.45277863090066844, -0.6872869362443107, 0.23180561229593924]}
    motion: {type: static}
  - id: "static_418"
    shape: {type: sphere, radius: 0.7373426168342572}
    pose: {position: [18.64245201583167, 9.949404574970252, 3.0862343463283812], orientation_wxyz: [0.8823308601198482, -0.3002061022890821, -0.33076560106605635, -0.14819806537190797]}
    motion: {type: static}
  - id: "static_419"
    shape: {type: sphere, radius: 0.6381806874866041}
    pose: {position: [45.635158121483954, 8.988595979753864, 2.079059505403058], orientation_wxyz: [0.20331948456761534, -0.8091307159685693, -0.5511663513109825, -0.013576628958926223]}
    motion: {type: static}
  - id: "static_420"
    shape: {type: sphere, radius: 1.4867630196481672}
    pose: {position: [41.44353726960716, -6.457575102417936, 4.36703163858518], orientation_wxyz: [0.49061352231396643, 0.506550268240974, -0.45292276071888465, 0.5454962605650606]}
    motion: {type: static}
  - id: "static_421"
    shape: {type: sphere, radius: 1.1438534325837517}
    pose: {position: [42.94543988715191, 3.3623737995062726, 8.497632656675076], orientation_wxyz: [-0.2567177609434838, -0.059688551856710785, -0.9488650979501231, 0.17374778814568137]}
    motion: {type: static}
  - id: "static_422"
    shape: {type: sphere, radius: 1.3124150783616642}
    pose: {position: [19.707741882405383, -3.2919127603067677, 7.317736532696365], orientation_wxyz: [0.08033992279695151, 0.9533379501078283, 0.08091421407507415, -0.2795445217667427]}
    motion: {type: static}
  - id: "static_423"
    shape: {type: sphere, radius: 0.5422743792668211}
    pose: {position: [48.500657715648586, 5.6072197768107515, 4.350311205598548], orientation_wxyz: [0.5537319944317511, 0.43005524359736547, -0.5463280739750977, 0.45821283415428904]}
    motion: {type: static}
  - id: "static_424"
    shape: {type: sphere, radius: 0.40163720506154094}
    pose: {position: [16.299327834628247, 1.3533921839016845, 0.2874519195181069], orientation_wxyz: [0.2611038343047784, 0.06231887307885806, 0.09856741460425761, -0.9582408937985043]}
    motion: {type: static}
  - id: "static_425"
    shape: {type: sphere, radius: 1.1795017786848343}
    pose: {position: [51.337418875709176, -3.5187517686641145, 5.482912831058249], orientation_wxyz: [0.3784002917939845, -0.6526269077748889, -0.21821027262618986, -0.6190925741266957]}
    motion: {type: static}
  - id: "static_426"
    shape: {type: sphere, radius: 0.696363509559034}
    pose: {position: [2.9187262150889093, -9.508292838977754, 4.870947791753101], orientation_wxyz: [0.2783107373425267, 0.8346894572197077, 0.10670113660488284, -0.46308909610716964]}
    motion: {type: static}
  - id: "static_427"
    shape: {type: sphere, radius: 0.31667622732282313}
    pose: {position: [15.230175930713045, 9.844686491370943, 7.8698789090137335], orientation_wxyz: [0.06549947082789598, -0.2131613499014164, 0.9597468619552336, -0.17075719368903072]}
    motion: {type: static}
  - id: "static_428"
    shape: {type: sphere, radius: 1.3445840262947448}
    pose: {position: [32.79815228773537, 5.308870521167194, 5.017168315252923], orientation_wxyz: [0.8982699465878152, 0.42192213163351117, -0.0133687254950932, -0.12212327818067406]}
    motion: {type: static}
  - id: "static_429"
    shape: {type: sphere, radius: 1.4629609684275868}
    pose: {position: [2.822005311241196, -2.9731539377446214, 0.12637838619242503], orientation_wxyz: [-0.0025146079575615043, -0.8870471403019297, 0.26754821166632736, -0.37624327510686273]}
    motion: {type: static}
  - id: "static_430"
    shape: {type: sphere, radius: 1.131725997760882}
    pose: {position: [52.485522108464295, -0.7512669680448489, 4.070784331115419], orientation_wxyz: [-0.16872124904793587, -0.3285985198414476, 0.5303999554843064, -0.7630413095632241]}
    motion: {type: static}
  - id: "static_431"
    shape: {type: sphere, radius: 1.4392421565117646}
    pose: {position: [53.06378327854969, -2.41069184076522, 4.274590684007908], orientation_wxyz: [0.7611238621041952, -0.34701209586310644, -0.35884704886734303, -0.41412783941614795]}
    motion: {type: static}
  - id: "static_432"
    shape: {type: sphere, radius: 0.8844612595436692}
    pose: {position: [34.03639757309932, -8.50489789551018, 9.39356155082366], orientation_wxyz: [0.6531066125637086, 0.347403259994566, 0.5939131201063103, -0.3162750912359261]}
    motion: {type: static}
  - id: "static_433"
    shape: {type: sphere, radius: 0.9001122578177254}
    pose: {position: [3.9087890922839175, 4.485918925237488, 1.0613950030884611], orientation_wxyz: [-0.12157564384437698, -0.3298311132698306, -0.5795134796822262, 0.735251607553229]}
    motion: {type: static}
  - id: "static_434"
    shape: {type: sphere, radius: 0.11137947358899829}
    pose: {position: [15.94544903635175, -8.418976705667877, 1.4619175365369619], orientation_wxyz: [0.6017324574689412, -0.4331539060796749, -0.6677378651535512, -0.06649726848891663]}
    motion: {type: static}
  - id: "static_435"
    shape: {type: sphere, radius: 0.24857353849665353}
    pose: {position: [15.231849039417181, -4.097754250086545, 6.207556385110854], orientation_wxyz: [0.46347105007300027, 0.606318605552501, 0.46937383462946214, -0.4441402229818142]}
    motion: {type: static}
  - id: "static_436"
    shape: {type: sphere, radius: 1.0449826729087965}
    pose: {position: [43.43239148945058, 7.922481065111565, 2.4151778630208476], orientation_wxyz: [0.677746509214347, 0.43104130086950443, 0.5324172472697128, -0.26719831773840547]}
    motion: {type: static}
  - id: "static_437"
    shape: {type: sphere, radius: 0.891006632736487}
    pose: {position: [12.082795222187041, 6.818620279421513, 1.053174989514133], orientation_wxyz: [0.7037535771990329, -0.48450216523728695, 0.3758232439698937, 0.35881115332705454]}
    motion: {type: static}
  - id: "static_438"
    shape: {type: sphere, radius: 0.11055282145119091}
    pose: {position: [4.6057365784651, -4.366607649957601, 5.898530566374274], orientation_wxyz: [0.12988395750239107, -0.6908149764844087, 0.0732894738334478, 0.7074839071481267]}
    motion: {type: static}
  - id: "static_439"
    shape: {type: sphere, radius: 0.7637602349998054}
    pose: {position: [46.09094757334226, -2.7310167550725994, 0.022177658201375516], orientation_wxyz: [0.11573191443434583, 0.3756129194241254, -0.4838631261571833, -0.7819191351338349]}
    motion: {type: static}
  - id: "static_440"
    shape: {type: sphere, radius: 0.16053101930589608}
    pose: {position: [37.298550889870356, -9.177928164304776, 6.761643484037966], orientation_wxyz: [0.1506853625525777, -0.3632045202517269, 0.46355911660363047, -0.7940335908478765]}
    motion: {type: static}
  - id: "static_441"
    shape: {type: sphere, radius: 1.2252921717018117}
    pose: {position: [26.081970567058267, 2.9425968224381585, 5.818247495464264], orientation_wxyz: [0.6999726947220417, 0.3596774862678551, -0.04700221998977233, -0.6151919406426203]}
    motion: {type: static}
  - id: "static_442"
    shape: {type: sphere, radius: 0.8366903900639583}
    pose: {position: [16.134149482722876, -0.3970327918978729, 1.5704175968066758], orientation_wxyz: [0.2152237763344906, -0.9217326761614764, -0.1520509050675059, 0.28454898008019014]}
    motion: {type: static}
  - id: "static_443"
    shape: {type: sphere, radius: 1.147900745858901}
    pose: {position: [14.513519803062094, 1.0741686336086946, 1.9367961949839574], orientation_wxyz: [0.7573261200988803, -0.006678324487402104, 0.3669676050090528, -0.5401363945078477]}
    motion: {type: static}
  - id: "static_444"
    shape: {type: sphere, radius: 0.41454700041696446}
    pose: {position: [36.54477877704172, -4.940885472426089, 9.048592244471024], orientation_wxyz: [-0.1036163073633498, -0.808102635876431, 0.1655886064182859, -0.5557105399058022]}
    motion: {type: static}
  - id: "static_445"
    shape: {type: sphere, radius: 1.1181218255437355}
    pose: {position: [33.41004342521762, -3.0698626557331217, 4.937712244339214], orientation_wxyz: [0.4580245655098185, 0.11697199087356347, 0.5762426885628122, -0.6666898938925944]}
    motion: {type: static}
  - id: "static_446"
    shape: {type: sphere, radius: 1.0957543000733714}
    pose: {position: [33.22681537002518, 2.9602800779632314, 7.990018948841961], orientation_wxyz: [0.2014755258181359, -0.8167659395862424, 0.2233340499474612, -0.4923646154651785]}
    motion: {type: static}
  - id: "static_447"
    shape: {type: sphere, radius: 0.905800999333861}
    pose: {position: [14.003516838713503, -8.396716799006835, 0.06900898522923415], orientation_wxyz: [0.5742275832791772, 0.589591828631525, -0.355863817049203, 0.44272463442580345]}
    motion: {type: static}
  - id: "static_448"
    shape: {type: sphere, radius: 0.9875837764342273}
    pose: {position: [19.964834439357325, 8.508180370402023, 5.048093009162798], orientation_wxyz: [0.45856486066953517, 0.5885414967902173, 0.33993257412059513, -0.5725233795809623]}
    motion: {type: static}
  - id: "static_449"
    shape: {type: sphere, radius: 0.894730725727344}
    pose: {position: [48.53790503638496, 5.134107988393131, 2.401995278346847], orientation_wxyz: [0.3547043052092519, -0.569644226825696, 0.7199439314343292, -0.17711873503686335]}
    motion: {type: static}
  - id: "static_450"
    shape: {type: sphere, radius: 0.36804977218558754}
    pose: {position: [15.99233844502399, -7.194255601653747, 2.3506796410108297], orientation_wxyz: [0.8602380299101244, 0.18919755718857184, -0.3920391860145801, -0.26551853584872476]}
    motion: {type: static}
  - id: "static_451"
    shape: {type: sphere, radius: 0.8317929144788746}
    pose: {position: [42.9428026709457, -3.3501577870155597, 0.49201575641524387], orientation_wxyz: [0.4988353448009561, -0.28794229247596165, 0.7614384532263629, -0.29742901157964236]}
    motion: {type: static}
  - id: "static_452"
    shape: {type: sphere, radius: 0.6395949554576862}
    pose: {position: [28.690296988669, -2.4323981570756015, 2.1576190544574994], orientation_wxyz: [0.23575671358884737, -0.9174497182000638, -0.045736586506019354, -0.3171954464162232]}
    motion: {type: static}
  - id: "static_453"
    shape: {type: sphere, radius: 1.492488420907184}
    pose: {position: [45.54381716851541, -6.30006235821657, 9.642404819852617], orientation_wxyz: [0.6715885060429814, 0.16320321916601865, 0.6930381471328836, -0.2050163759884185]}
    motion: {type: static}
  - id: "static_454"
    shape: {type: sphere, radius: 0.19819048414449564}
    pose: {position: [5.217441936173868, -6.363553720122182, 4.002557078260019], orientation_wxyz: [0.5957572869197438, 0.2193316253213598, -0.7587365473595993, 0.1458963499089384]}
    motion: {type: static}
  - id: "static_455"
    shape: {type: sphere, radius: 0.7062456416098079}
    pose: {position: [19.051328706940215, -7.8795143251213995, 8.073392956662998], orientation_wxyz: [-0.5327813648749558, -0.3838386911098238, 0.6587719514839401, -0.3671939438322994]}
    motion: {type: static}
  - id: "static_456"
    shape: {type: sphere, radius: 0.47769816185623826}
    pose: {position: [21.24878633893872, 8.428100726770733, 1.75124428931286], orientation_wxyz: [0.30210427164253023, -0.8048642000972768, -0.45996680479898805, -0.22216472928913933]}
    motion: {type: static}
  - id: "static_457"
    shape: {type: sphere, radius: 0.792206616532879}
    pose: {position: [43.736862363664706, 0.49630126194917246, 0.2174003677320424], orientation_wxyz: [0.7048082791212552, -0.5478096902599459, 0.10096974478860091, -0.4392663697311253]}
    motion: {type: static}
  - id: "static_458"
    shape: {type: sphere, radius: 0.05714699429254978}
    pose: {position: [24.268600753986963, 7.359872798633788, 0.14793449891804533], orientation_wxyz: [0.6043411330165215, -0.5747719182955817, -0.5400253090012841, 0.11305619187462468]}
    motion: {type: static}
  - id: "static_459"
    shape: {type: sphere, radius: 0.5693641932864142}
    pose: {position: [9.251352877324255, 7.579597031157853, 2.935284612283561], orientation_wxyz: [-0.2999832248637406, -0.6559072984494166, -0.5471350938491495, 0.4247809667579524]}
    motion: {type: static}
  - id: "static_460"
    shape: {type: sphere, radius: 0.4520955850672718}
    pose: {position: [49.83560657440001, 3.934615255536782, 6.343786625485235], orientation_wxyz: [0.5319487818169844, 0.3630881917878628, -0.603821596791147, 0.46967748270088083]}
    motion: {type: static}
  - id: "static_461"
    shape: {type: sphere, radius: 0.6146840692895753}
    pose: {position: [52.089476872251254, -7.938574247514543, 8.956236248131164], orientation_wxyz: [-0.01736010643571087, -0.5236863505414602, -0.12829824561743491, 0.8420159102609617]}
    motion: {type: static}
  - id: "static_462"
    shape: {type: sphere, radius: 0.0839035026365876}
    pose: {position: [48.812693469404664, -8.34070014185108, 5.990302092558316], orientation_wxyz: [0.7029095241792558, 0.1328227154071179, -0.6858536521518999, 0.13372021133647918]}
    motion: {type: static}
  - id: "static_463"
    shape: {type: sphere, radius: 0.20216038675038422}
    pose: {position: [42.345437182814436, 3.8048290775169473, 8.170475090945734], orientation_wxyz: [0.1750299609601283, 0.9600261248863912, -0.16747785525045905, -0.1402338058480242]}
    motion: {type: static}
  - id: "static_464"
    shape: {type: sphere, radius: 0.9140225083699215}
    pose: {position: [51.98034962977087, 9.11021961290092, 2.922313173372978], orientation_wxyz: [0.5887554150791967, 0.058619755701156254, 0.08845394693713513, 0.8013155962089483]}
    motion: {type: static}
  - id: "static_465"
    shape: {type: sphere, radius: 0.6962995610643651}
    pose: {position: [50.01224640015653, 1.7063198887151803, 7.481532677804612], orientation_wxyz: [-0.25731789190494525, 0.6220209315264261, 0.6237978292823554, 0.3971822395717278]}
    motion: {type: static}
  - id: "static_466"
    shape: {type: sphere, radius: 0.18951211604296203}
    pose: {position: [42.63056212341764, -4.767191400723714, 2.4391326024318127], orientation_wxyz: [-0.013934321844657597, -0.17057267983147298, -0.9851096019149753, 0.016427653050812337]}
    motion: {type: static}
  - id: "static_467"
    shape: {type: sphere, radius: 0.73600006881823}
    pose: {position: [23.206233284390485, 9.727736125023387, 4.287627311595204], orientation_wxyz: [0.8808895633448252, -0.38097566305850833, 0.06762823146109778, -0.2726124422265751]}
    motion: {type: static}
  - id: "static_468"
    shape: {type: sphere, radius: 0.8665334052517087}
    pose: {position: [12.387349040498012, 6.289975380150349, 8.315375419462075], orientation_wxyz: [0.8247788417794849, -0.25510314269830203, 0.3074704964703654, 0.4001551480846001]}
    motion: {type: static}
  - id: "static_469"
    shape: {type: sphere, radius: 0.6326156436777527}
    pose: {position: [29.918021790517948, -9.282761920113938, 8.50874171337247], orientation_wxyz: [0.6440131469792241, -0.5804632165712761, 0.4211660577695676, 0.2663243746045143]}
    motion: {type: static}
  - id: "static_470"
    shape: {type: sphere, radius: 1.4274247197084466}
    pose: {position: [28.6437188402584, 7.829535818442142, 6.607589070370202], orientation_wxyz: [0.43841815734895606, -0.3530242059175993, -0.2013477970523407, 0.8016373830886158]}
    motion: {type: static}
  - id: "static_471"
    shape: {type: sphere, radius: 1.1150501203348864}
    pose: {position: [15.451366378183316, -7.87348873662157, 9.676346630144009], orientation_wxyz: [0.09641852641737005, -0.12574032088314693, -0.9542706293892166, 0.2534963616165224]}
    motion: {type: static}
  - id: "static_472"
    shape: {type: sphere, radius: 0.167135413630225}
    pose: {position: [28.80150053019173, 2.204925040762342, 3.832280603768561], orientation_wxyz: [0.25753312474217244, -0.950862965264852, -0.08444561060532947, -0.14968383278683917]}
    motion: {type: static}
  - id: "static_473"
    shape: {type: sphere, radius: 0.9626831333025843}
    pose: {position: [39.58898534960919, -5.873964536947971, 4.678280913967723], orientation_wxyz: [0.43092776502623065, -0.34118178151679335, 0.38982097956245243, 0.7388747236057644]}
    motion: {type: static}
  - id: "static_474"
    shape: {type: sphere, radius: 1.3034268582869244}
    pose: {position: [41.84558741075069, 2.1269709095454594, 4.932682273608896], orientation_wxyz: [0.6354078628848023, 0.2400284086217788, 0.7304355592500904, -0.07146400927510549]}
    motion: {type: static}
  - id: "static_475"
    shape: {type: sphere, radius: 0.7289799275153114}
    pose: {position: [47.88599847317551, -9.999286658998031, 6.975737386808557], orientation_wxyz: [0.037783917836238495, 0.4119856803082754, 0.5369716798127151, 0.7351881322851879]}
    motion: {type: static}
  - id: "static_476"
    shape: {type: sphere, radius: 0.9510577787443609}
    pose: {position: [54.762428687627725, -3.8216131276890986, 3.8405497494121885], orientation_wxyz: [-0.20148249950622066, 0.6786293631948268, 0.2664837881683899, 0.654105022489458]}
    motion: {type: static}
  - id: "static_477"
    shape: {type: sphere, radius: 1.2537364278126446}
    pose: {position: [14.987972174887627, -7.119969638302344, 4.893324028307331], orientation_wxyz: [-0.043498698347563675, -0.3780882242690704, -0.8410772700769773, 0.3843776576116105]}
    motion: {type: static}
  - id: "static_478"
    shape: {type: sphere, radius: 0.9007413530299284}
    pose: {position: [11.678385179388657, 1.517722435293667, 8.84192816156777], orientation_wxyz: [0.17323973159257028, 0.7480696585253277, -0.022155779994815272, -0.6402256655307996]}
    motion: {type: static}
  - id: "static_479"
    shape: {type: sphere, radius: 1.0392346307114164}
    pose: {position: [11.533894149453028, 0.8630099002495601, 5.661466562945025], orientation_wxyz: [0.5668114686904902, 0.4299336135566174, 0.36599684266049237, 0.59994012872755]}
    motion: {type: static}
  - id: "static_480"
    shape: {type: sphere, radius: 0.40141014143638154}
    pose: {position: [12.229927325334613, 8.710133517781301, 5.286258112127014], orientation_wxyz: [0.3032256170650774, -0.7318936662060282, -0.07128818524086866, 0.606056004976492]}
    motion: {type: static}
  - id: "static_481"
    shape: {type: sphere, radius: 0.31720025411130687}
    pose: {position: [5.225338238000639, -5.936655310559824, 2.880642658410536], orientation_wxyz: [0.5787981502091039, -0.3039623771163052, -0.34655913247845155, -0.6726784836072192]}
    motion: {type: static}
  - id: "static_482"
    shape: {type: sphere, radius: 1.1006838554071485}
    pose: {position: [23.231138170548515, 5.72840120321262, 2.274024141289358], orientation_wxyz: [-0.16089511870573422, 0.06273382536318997, -0.979216956036202, -0.10635497610908091]}
    motion: {type: static}
  - id: "static_483"
    shape: {type: sphere, radius: 0.7974294020768393}
    pose: {position: [28.64592143218826, 6.771316505381694, 6.3548238454930015], orientation_wxyz: [0.7356010848954286, -0.1385097151011484, 0.6539217118572265, -0.10996589237114285]}
    motion: {type: static}
  - id: "static_484"
    shape: {type: sphere, radius: 0.5125905124260225}
    pose: {position: [16.20254480900008, -7.5290349746971135, 7.771252964470172], orientation_wxyz: [0.7365357811532244, -0.130615299590702, -0.6475998225078976, -0.14515218386776038]}
    motion: {type: static}
  - id: "static_485"
    shape: {type: sphere, radius: 0.5459213355911589}
    pose: {position: [42.39219212264219, -1.3877486181428562, 1.1028155553841723], orientation_wxyz: [0.6128643947578681, 0.37977833885967227, -0.42773206707075073, -0.5451705474165333]}
    motion: {type: static}
  - id: "static_486"
    shape: {type: sphere, radius: 0.525785648738165}
    pose: {position: [12.492382176153466, 1.0145474606412446, 3.654514663021576], orientation_wxyz: [0.7573556115151409, -0.16369874131388384, -0.5573771628317205, -0.2982379891168109]}
    motion: {type: static}
  - id: "static_487"
    shape: {type: sphere, radius: 0.08011321014216052}
    pose: {position: [56.93946061954204, 0.3900316002191424, 2.7976785858670237], orientation_wxyz: [0.05667641404196457, 0.3300952058711347, 0.8780491323571654, 0.3418401092895127]}
    motion: {type: static}
  - id: "static_488"
    shape: {type: sphere, radius: 0.2553000601325319}
    pose: {position: [46.051824175839826, 6.7383064639434735, 6.755886017676051], orientation_wxyz: [0.477310607588759, -0.300367722359493, 0.6441201985531493, 0.516781370662364]}
    motion: {type: static}
  - id: "static_489"
    shape: {type: sphere, radius: 1.4370289162850236}
    pose: {position: [44.35129385515283, 1.7897577668902684, 5.228376446278821], orientation_wxyz: [0.31328606946221393, 0.6694152470160716, 0.5328674786004953, 0.41205256459980866]}
    motion: {type: static}
  - id: "static_490"
    shape: {type: sphere, radius: 0.7349560107390697}
    pose: {position: [33.1223861626975, 1.8606745445025812, 4.42382121038296], orientation_wxyz: [0.18335880905957117, -0.9244752021312433, 0.2336519676043401, -0.2390228144325828]}
    motion: {type: static}
  - id: "static_491"
    shape: {type: sphere, radius: 0.21560344781035573}
    pose: {position: [23.47937907855198, 1.9053307390555325, 4.222473985635791], orientation_wxyz: [0.010170980372967403, -0.8567180385099866, 0.12455068575552865, -0.5004177058495046]}
    motion: {type: static}
  - id: "static_492"
    shape: {type: sphere, radius: 0.6984520333477684}
    pose: {position: [19.512409662012928, 9.920849312737655, 1.136586218266331], orientation_wxyz: [0.7948276067244718, -0.38958526692308515, -0.420063126327825, -0.20004840735384613]}
    motion: {type: static}
  - id: "static_493"
    shape: {type: sphere, radius: 0.8384759503502627}
    pose: {position: [58.531402581619346, -0.6280672609289955, 1.685992326614979], orientation_wxyz: [0.6144642779171965, -0.11464580608797287, 0.7473865061717554, 0.22517415638237376]}
    motion: {type: static}
  - id: "static_494"
    shape: {type: sphere, radius: 1.3628777382142092}
    pose: {position: [47.609235238642086, -8.79462767323342, 0.7002654653437645], orientation_wxyz: [0.44581697575826995, -0.5615090615567948, -0.4150575640379137, -0.5600732241861515]}
    motion: {type: static}
  - id: "static_495"
    shape: {type: sphere, radius: 1.144250262735252}
    pose: {position: [19.895653534640193, -6.184073181333383, 9.927246573702655], orientation_wxyz: [0.8116035713039602, 0.3294376725314697, -0.3112137647289543, -0.36866849011942554]}
    motion: {type: static}
  - id: "static_496"
    shape: {type: sphere, radius: 1.0954541458756462}
    pose: {position: [43.312517444893835, -6.464160505689618, 6.146581140282005], orientation_wxyz: [0.2991931039320236, 0.8552510965763025, -0.09224877924376271, -0.41293971847303407]}
    motion: {type: static}
  - id: "static_497"
    shape: {type: sphere, radius: 0.8497904464152778}
    pose: {position: [25.680497596866914, 3.2797847480666924, 2.5038870002212112], orientation_wxyz: [0.6954255170976089, -0.024737372186093787, 0.7181405271812052, 0.006752466715967853]}
    motion: {type: static}
  - id: "static_498"
    shape: {type: sphere, radius: 1.4299971126266091}
    pose: {position: [53.3591619919496, -1.2626250049920067, 0.7260229511525307], orientation_wxyz: [0.3498461497670506, 0.602841442782397, -0.2861834161396097, 0.6574868201598199]}
    motion: {type: static}
  - id: "static_499"
    shape: {type: sphere, radius: 0.666706670146457}
    pose: {position: [18.017433027813635, 8.451914424356492, 3.3062916077934226], orientation_wxyz: [-0.018932336621601924, -0.5228961073835497, -0.08205905856125226, 0.8482261127914059]}
    motion: {type: static}
  - id: "static_500"
    shape: {type: sphere, radius: 0.6859022556840803}
    pose: {position: [50.32992060754119, -5.3741522194423474, 0.7413457653868949], orientation_wxyz: [0.2003970657017727, 0.31115977588846144, -0.2835926365346321, -0.8846444632904781]}
    motion: {type: static}
  - id: "static_501"
    shape: {type: sphere, radius: 0.11381732007514653}
    pose: {position: [32.55788229387547, -9.089725069349953, 8.83956817118228], orientation_wxyz: [0.33664805533421427, 0.4258588338243623, -0.007752268359412756, 0.8397929761725385]}
    motion: {type: static}
  - id: "static_502"
    shape: {type: sphere, radius: 1.1162376060126242}
    pose: {position: [57.01420968850273, 1.930482168043735, 1.4924423028306], orientation_wxyz: [0.49163537527468454, -0.7173286448284022, 0.32748866293846685, 0.36943937084986367]}
    motion: {type: static}
  - id: "static_503"
    shape: {type: sphere, radius: 0.567895976305533}
    pose: {position: [1.2813097011196684, 5.82209862935586, 4.9504835547797486], orientation_wxyz: [0.3954145676898151, -0.4741348355256468, -0.43953580476209153, 0.6524199213174634]}
    motion: {type: static}
  - id: "static_504"
    shape: {type: sphere, radius: 1.0480840167203942}
    pose: {position: [22.19238765507489, -9.697201854388961, 9.3835144392704], orientation_wxyz: [0.7067997116539391, 0.28939950944927784, -0.638677303931648, -0.093666391939838]}
    motion: {type: static}
  - id: "static_505"
    shape: {type: sphere, radius: 1.1108315639417585}
    pose: {position: [1.186351749580905, 9.598382341464333, 0.592001482421427], orientation_wxyz: [0.3573065508923411, 0.16924855518402035, -0.6187650981835414, 0.6788348168203019]}
    motion: {type: static}
  - id: "static_506"
    shape: {type: sphere, radius: 1.070021094802495}
    pose: {position: [30.994448407483773, 9.745014951926262, 3.0318119622684003], orientation_wxyz: [0.14440073853529134, -0.5825119074057978, 0.1592955599202894, -0.7838706711126543]}
    motion: {type: static}
  - id: "static_507"
    shape: {type: sphere, radius: 0.7596746457578613}
    pose: {position: [22.596553501343955, -0.7699296033227849, 9.796366342533211], orientation_wxyz: [0.2563957575001071, -0.5987714818714978, 0.19726016536984156, -0.7326816192532876]}
    motion: {type: static}
  - id: "static_508"
    shape: {type: sphere, radius: 0.7988251222046026}
    pose: {position: [47.18797624276201, -5.402047196862809, 0.8265490757494387], orientation_wxyz: [0.4143172724411729, 0.8288422438793841, 0.27839980777422496, -0.2526960220287784]}
    motion: {type: static}
  - id: "static_509"
    shape: {type: sphere, radius: 0.587366299877574}
    pose: {position: [39.05729399759576, 3.77814016886958, 4.857322971129835], orientation_wxyz: [0.2835213565022655, -0.784196264829389, -0.34691280831773974, -0.429305674385803]}
    motion: {type: static}
  - id: "static_510"
    shape: {type: sphere, radius: 1.1926968441453065}
    pose: {position: [31.514888228838668, -6.542901809141767, 3.4656085829660332], orientation_wxyz: [0.6857422676634977, 0.06100198899912551, 0.6947164599237301, -0.20833948254931084]}
    motion: {type: static}
  - id: "static_511"
    shape: {type: sphere, radius: 0.6955995207038205}
    pose: {position: [33.238964216062975, -9.77157895348287, 4.1847142136054], orientation_wxyz: [0.6332219359601842, 0.34115038483102594, -0.33457278105493543, 0.6088574947601827]}
    motion: {type: static}
  - id: "static_512"
    shape: {type: sphere, radius: 0.19474596515553383}
    pose: {position: [2.9602945347282272, -2.7027750128765993, 6.635741362170004], orientation_wxyz: [0.045486189632822, -0.8054598265354512, -0.12640270849768706, 0.5772242455706593]}
    motion: {type: static}
  - id: "static_513"
    shape: {type: sphere, radius: 1.1395563986149835}
    pose: {position: [23.39532171264964, -8.319522272340071, 4.684317812877148], orientation_wxyz: [0.14837059482588286, 0.12347558881053695, 0.9766428732516067, 0.09438561164579655]}
    motion: {type: static}
  - id: "static_514"
    shape: {type: sphere, radius: 1.0985557618464181}
    pose: {position: [14.88595426442272, -2.6913746323544085, 9.782158403037997], orientation_wxyz: [0.18860563752493797, 0.41688874309848106, 0.006497692342226469, 0.8891509823229159]}
    motion: {type: static}
  - id: "static_515"
    shape: {type: sphere, radius: 1.0852749947201732}
    pose: {position: [21.406369323951083, 8.96884886800072, 4.328962475665352], orientation_wxyz: [0.0722047466633127, 0.6406839730401862, -0.756494929427691, -0.10966286061799452]}
    motion: {type: static}
  - id: "static_516"
    shape: {type: sphere, radius: 0.340265704013092}
    pose: {position: [24.430555606925754, 3.888315834342137, 9.319216871540462], orientation_wxyz: [0.11868268924475933, -0.6839110219622577, -0.12274335369525369, 0.7093054366320716]}
    motion: {type: static}
  - id: "static_517"
    shape: {type: sphere, radius: 0.5440527733181418}
    pose: {position: [31.03745183992369, 5.401441460968384, 1.1113493622402726], orientation_wxyz: [0.8157506521376967, 0.33610521644958413, -0.0644951444346909, 0.4662880369006364]}
    motion: {type: static}
  - id: "static_518"
    shape: {type: sphere, radius: 0.6886907482603584}
    pose: {position: [8.538803741825173, -7.60649398675594, 2.136076704621911], orientation_wxyz: [0.42839351274559745, -0.47498521007838573, -0.3732684267645786, -0.6719663161386707]}
    motion: {type: static}
  - id: "static_519"
    shape: {type: sphere, radius: 1.2869282333937875}
    pose: {position: [34.698551040699655, -4.634890012428325, 5.623225972063804], orientation_wxyz: [0.7725304898254036, 0.15666550619106623, 0.2825922681342775, -0.5466206833360255]}
    motion: {type: static}
  - id: "static_520"
    shape: {type: sphere, radius: 1.1424592576351504}
    pose: {position: [0.6159571813212761, -7.753753824364534, 9.127313915180292], orientation_wxyz: [0.43698342146834457, 0.5637703596854602, 0.327133355784727, -0.6198324277052379]}
    motion: {type: static}
  - id: "static_521"
    shape: {type: sphere, radius: 0.32075151117062134}
    pose: {position: [54.87824899476958, 3.3970517671510194, 2.9244069354458335], orientation_wxyz: [0.21516542147139142, 0.6561054371678092, 0.2227811942885526, 0.6881845945625653]}
    motion: {type: static}
  - id: "static_522"
    shape: {type: sphere, radius: 0.7813906498959975}
    pose: {position: [12.922636234232169, -3.1003193173062567, 5.936888100280687], orientation_wxyz: [0.08272813247732691, 0.5196266515455035, 0.13331783818232554, 0.8398634133731584]}
    motion: {type: static}
  - id: "static_523"
    shape: {type: sphere, radius: 1.37885106567564}
    pose: {position: [16.945014529761448, 3.2884807293621687, 8.827040754283306], orientation_wxyz: [0.7331417182817969, -0.5544202882774992, 0.3913243882539348, -0.0445711568033938]}
    motion: {type: static}
  - id: "static_524"
    shape: {type: sphere, radius: 0.09836797401314758}
    pose: {position: [19.651912002873775, 9.338234364751955, 0.2896829297941239], orientation_wxyz: [-0.474821946524331, 0.49637419872792904, -0.6060873351636417, -0.40101735135812644]}
    motion: {type: static}
  - id: "static_525"
    shape: {type: sphere, radius: 0.08806207518414108}
    pose: {position: [30.55804191039813, 9.657337866110904, 5.332423202866956], orientation_wxyz: [0.518121488000301, -0.09964763403613722, 0.849471678889639, -0.004282460481067965]}
    motion: {type: static}
  - id: "static_526"
    shape: {type: sphere, radius: 1.3353081877091626}
    pose: {position: [54.08254053474321, 5.631676807504542, 2.11173828509706], orientation_wxyz: [0.06798005062817497, -0.5698031113062337, -0.6678373621632587, 0.474021502424887]}
    motion: {type: static}
  - id: "static_527"
    shape: {type: sphere, radius: 0.9159285097424824}
    pose: {position: [9.373710015465495, -6.374376717391459, 8.912020917037148], orientation_wxyz: [0.3070281991261242, -0.500096325310251, -0.7798029153496591, 0.2180476176543213]}
    motion: {type: static}
  - id: "static_528"
    shape: {type: sphere, radius: 0.6331422888474592}
    pose: {position: [10.021709558336756, -1.5876489833922989, 5.99533017453183], orientation_wxyz: [0.43898182981348655, -0.19716439342577222, 0.4749259136848079, 0.7367947689616837]}
    motion: {type: static}
  - id: "static_529"
    shape: {type: sphere, radius: 0.8993699430088504}
    pose: {position: [24.01416465977676, 3.8473098345691987, 5.591373864345116], orientation_wxyz: [0.6697604511784829, -0.22693226558504237, 0.6697377120074887, 0.22665851404394496]}
    motion: {type: static}
  - id: "static_530"
    shape: {type: sphere, radius: 0.8611714150362444}
    pose: {position: [59.181262301751055, 3.3273296771705354, 4.104111053524955], orientation_wxyz: [0.5015592476698171, -0.714826140381746, 0.3593546598763528, 0.32912936442829627]}
    motion: {type: static}
  - id: "static_531"
    shape: {type: sphere, radius: 1.0789875311353012}
    pose: {position: [55.810866625311505, -2.3735443727400547, 1.079032169648232], orientation_wxyz: [0.653768003196075, -0.10627974118775504, 0.32750611004403957, -0.6738187905467626]}
    motion: {type: static}
  - id: "static_532"
    shape: {type: sphere, radius: 0.05510545126510836}
    pose: {position: [42.051919451897504, -9.031454579590264, 2.466803709103731], orientation_wxyz: [0.08847995891423344, 0.6390315185036327, -0.050464805819140784, -0.7624062687328282]}
    motion: {type: static}
  - id: "static_533"
    shape: {type: sphere, radius: 1.0434592270035719}
    pose: {position: [51.316723805195146, -8.68755904082237, 0.8543705978589011], orientation_wxyz: [0.3488910218917123, 0.37245238736846453, -0.058807999641738246, -0.8579603097842144]}
    motion: {type: static}
  - id: "static_534"
    shape: {type: sphere, radius: 0.3189885272079619}
    pose: {position: [9.13080042027839, -9.188142568251838, 9.088980877256889], orientation_wxyz: [-0.10750696705841947, 0.16464372497090962, -0.8303164882034868, -0.5214491588630978]}
    motion: {type: static}
  - id: "static_535"
    shape: {type: sphere, radius: 0.5042607104212938}
    pose: {position: [11.172214363703969, 2.6472274251892074, 9.228822492318034], orientation_wxyz: [0.19403250803659502, 0.9224485028301503, -0.21753054014166134, 0.2532204761805803]}
    motion: {type: static}
  - id: "static_536"
    shape: {type: sphere, radius: 0.1323042194235287}
    pose: {position: [25.960732362378334, 9.34082097369409, 3.0244751556493377], orientation_wxyz: [0.31192550740792274, -0.6054537901611909, 0.3315825237423824, 0.65282556303839]}
    motion: {type: static}
  - id: "static_537"
    shape: {type: sphere, radius: 1.4846169375761304}
    pose: {position: [59.40613534864792, 5.629997505072735, 7.670696159259255], orientation_wxyz: [-0.3943740876080203, -0.5822657454228112, 0.4028292647115993, -0.585802239857848]}
    motion: {type: static}
  - id: "static_538"
    shape: {type: sphere, radius: 0.7255288493092491}
    pose: {position: [29.407042059968585, -6.132045762629552, 2.1847123169621616], orientation_wxyz: [-0.033663012975316264, -0.6477498086679505, 0.2256190834169353, -0.7268995915022646]}
    motion: {type: static}
  - id: "static_539"
    shape: {type: sphere, radius: 1.3730587926100106}
    pose: {position: [30.78490139910833, -1.7693747976774503, 9.492281741459893], orientation_wxyz: [0.2261080947984049, -0.6348945221374883, -0.6955649718027495, 0.24894466298253165]}
    motion: {type: static}
  - id: "static_540"
    shape: {type: sphere, radius: 1.1689262039177462}
    pose: {position: [7.608338559047612, 4.516785022085969, 2.364611025151959], orientation_wxyz: [0.4428295917184105, 0.33761606484424533, 0.8277021169652694, 0.06947338359978933]}
    motion: {type: static}
  - id: "static_541"
    shape: {type: sphere, radius: 1.1536802526296592}
    pose: {position: [12.887780749230632, -6.710652427713864, 5.776004562956087], orientation_wxyz: [0.37946387993036595, 0.2920561118702863, 0.3835142965834289, 0.7897006873895458]}
    motion: {type: static}
  - id: "static_542"
    shape: {type: sphere, radius: 0.7812368177489588}
    pose: {position: [0.9287433607418993, 6.666397440454418, 6.49754054196768], orientation_wxyz: [0.6138252689681226, -0.5578247103695689, -0.5584462247821534, -0.013709329082005173]}
    motion: {type: static}
  - id: "static_543"
    shape: {type: sphere, radius: 0.3084992006526135}
    pose: {position: [46.968994227403996, -2.002558582471215, 9.085492524669549], orientation_wxyz: [0.22616056067092333, -0.8815211182091298, 0.08270233086577206, 0.4061185090804254]}
    motion: {type: static}
  - id: "static_544"
    shape: {type: sphere, radius: 1.2770061169789397}
    pose: {position: [55.39141820169177, 1.370575477260779, 7.08745378504749], orientation_wxyz: [0.2604729866791542, -0.13323988249034954, -0.9178249072529805, 0.2683251694315252]}
    motion: {type: static}
  - id: "static_545"
    shape: {type: sphere, radius: 1.3075089879915731}
    pose: {position: [2.933192173024537, -8.822010246534688, 8.67548371704722], orientation_wxyz: [0.09761808666574778, -0.697894155970556, 0.08237342050071955, 0.7047191467619389]}
    motion: {type: static}
  - id: "static_546"
    shape: {type: sphere, radius: 0.1138382858641106}
    pose: {position: [25.111767119538605, 1.7887713179296831, 3.039473661338513], orientation_wxyz: [0.6405002425923165, 0.15369783751661484, 0.750429566744069, 0.05469807435558094]}
    motion: {type: static}
  - id: "static_547"
    shape: {type: sphere, radius: 0.30372438600963864}
    pose: {position: [44.498912570950985, -9.328409817778018, 0.4489178435711194], orientation_wxyz: [0.5544187349524555, 0.049498897266998965, -0.7819335380175827, 0.2806237118035033]}
    motion: {type: static}
  - id: "static_548"
    shape: {type: sphere, radius: 0.9179949465821992}
    pose: {position: [2.1391700221736243, -0.25937241705151237, 0.8470613893732115], orientation_wxyz: [0.6115237862958401, -0.1699634983813402, 0.21966982815451475, 0.7408753165080761]}
    motion: {type: static}
  - id: "static_549"
    shape: {type: sphere, radius: 1.3843055295447226}
    pose: {position: [50.102409048689374, -8.374273470145193, 5.196246628121656], orientation_wxyz: [0.41322339351386306, -0.5635704589415028, -0.2131973792883071, -0.6827749573072731]}
    motion: {type: static}
  - id: "static_550"
    shape: {type: sphere, radius: 0.5619026387532043}
    pose: {position: [21.460961030218904, -8.423575558031459, 7.346720732200395], orientation_wxyz: [0.362849539011925, 0.4795408235448445, -0.5573434126423931, -0.5724937824788117]}
    motion: {type: static}
  - id: "static_551"
    shape: {type: sphere, radius: 1.2243211697517542}
    pose: {position: [8.715150279098438, -2.6153134518968653, 2.9551629138056157], orientation_wxyz: [0.264675560959909, 0.07698059374316776, 0.42728973146535143, 0.8610716120055142]}
    motion: {type: static}
  - id: "static_552"
    shape: {type: sphere, radius: 0.3055341529816276}
    pose: {position: [17.81279792781167, 9.834610018604689, 0.23483864477123584], orientation_wxyz: [0.1887361170046191, -0.4762245488406484, 0.8548139196145194, -0.08295794146916666]}
    motion: {type: static}
  - id: "static_553"
    shape: {type: sphere, radius: 1.324654984898115}
    pose: {position: [55.46239942179729, -0.6720290257407093, 7.127802228012553], orientation_wxyz: [0.6965180431077052, -0.1254539022847439, -0.6946047446616195, -0.12902783699849227]}
    motion: {type: static}
  - id: "static_554"
    shape: {type: sphere, radius: 0.21843280809357113}
    pose: {position: [16.6419156057365, 3.7079227270628667, 2.185192501718345], orientation_wxyz: [0.5127289440098275, -0.4109554360488042, 0.7025616925825762, 0.2731880811309494]}
    motion: {type: static}
  - id: "static_555"
    shape: {type: sphere, radius: 1.2593591923718}
    pose: {position: [13.508681364022156, -4.8528751376490575, 4.344706298486599], orientation_wxyz: [0.40600710188685885, 0.25460958537906003, -0.27372713988776753, -0.8339098543244344]}
    motion: {type: static}
  - id: "static_556"
    shape: {type: sphere, radius: 0.12856668617731679}
    pose: {position: [46.63411257423281, -3.831288087127196, 9.339623852566966], orientation_wxyz: [0.35327083061622344, -0.6180495125209295, -0.3160622449957201, -0.6271516384389265]}
    motion: {type: static}
  - id: "static_557"
    shape: {type: sphere, radius: 1.3482002992089985}
    pose: {position: [40.6832875410238, 7.925123439892193, 1.7705861102787612], orientation_wxyz: [0.43083635615227317, 0.3695244950961717, -0.5838881298797348, 0.5804363302954915]}
    motion: {type: static}
  - id: "static_558"
    shape: {type: sphere, radius: 0.9644792030444836}
    pose: {position: [0.8892632751228247, -6.232694037399615, 8.317623051387763], orientation_wxyz: [0.4888678383551257, -0.7865173236207723, -0.3659554826995858, -0.09206150633417351]}
    motion: {type: static}
  - id: "static_559"
    shape: {type: sphere, radius: 0.21285843367418655}
    pose: {position: [45.51173373222505, -7.00939293525249, 3.1804296898067963], orientation_wxyz: [-0.30705742397486746, 0.6299745298968343, -0.32570569206653666, -0.6346366143066753]}
    motion: {type: static}
  - id: "static_560"
    shape: {type: sphere, radius: 1.4773313801920434}
    pose: {position: [30.35528169094118, 0.039987813402257544, 7.606900125538738], orientation_wxyz: [-0.20976561957700185, -0.44340616952458617, 0.5925494477158005, -0.6389636184343441]}
    motion: {type: static}
  - id: "static_561"
    shape: {type: sphere, radius: 1.4583402182251373}
    pose: {position: [31.672720842413074, 5.052080754921606, 0.2084454511479783], orientation_wxyz: [0.1736629813193188, -0.8306610825990969, -0.17130530909920305, 0.5004975782648793]}
    motion: {type: static}
  - id: "static_562"
    shape: {type: sphere, radius: 1.3916647494459595}
    pose: {position: [46.40487342978974, 3.0865427516510007, 0.9129577530991673], orientation_wxyz: [0.7808973326275007, 0.20590443417854648, -0.5846378910578822, -0.07746777536665758]}
    motion: {type: static}
  - id: "static_563"
    shape: {type: sphere, radius: 1.0566247410109366}
    pose: {position: [14.834707224426806, -6.948404551161813, 4.745226641131923], orientation_wxyz: [0.3057361304218892, -0.8444436857563314, -0.4355129416572711, 0.061390209235201124]}
    motion: {type: static}
  - id: "static_564"
    shape: {type: sphere, radius: 1.1505614463378286}
    pose: {position: [10.13666916249695, 3.3418458930186468, 5.20344442606429], orientation_wxyz: [0.18535576712880805, 0.6988319300976842, -0.1419263900336688, 0.6761169077016542]}
    motion: {type: static}
  - id: "static_565"
    shape: {type: sphere, radius: 0.4094256452634973}
    pose: {position: [4.211918723794064, -8.322447880650845, 0.6584892157921918], orientation_wxyz: [0.3274350982141297, 0.3067954496724291, 0.891347992789525, -0.06451018731859372]}
    motion: {type: static}
  - id: "static_566"
    shape: {type: sphere, radius: 0.6649235727142202}
    pose: {position: [54.11881265522945, 9.252210048101958, 3.7630036516332552], orientation_wxyz: [0.21752979081475474, 0.6973976078814459, 0.039039475333610296, -0.681757497938235]}
    motion: {type: static}
  - id: "static_567"
    shape: {type: sphere, radius: 0.416031524442708}
    pose: {position: [15.976289733901357, -3.997747626021935, 5.319955814359066], orientation_wxyz: [0.5332612420889168, 0.5727022159390796, 0.4388865054746985, -0.44161437347131377]}
    motion: {type: static}
  - id: "static_568"
    shape: {type: sphere, radius: 0.7014316138443643}
    pose: {position: [30.953509119112997, 8.727929216521694, 2.763362136560951], orientation_wxyz: [0.716859128720482, 0.164935552053097, 0.6608505332738257, 0.14894907153370157]}
    motion: {type: static}
  - id: "static_569"
    shape: {type: sphere, radius: 0.26194142238534335}
    pose: {position: [32.164770001308526, -4.197113644713244, 6.701472872976702], orientation_wxyz: [0.3311873721707813, -0.18489976250212026, -0.8016939171518932, 0.46196738580004243]}
    motion: {type: static}
  - id: "static_570"
    shape: {type: sphere, radius: 0.12747808650325262}
    pose: {position: [46.407931926488196, -1.969112852304125, 1.3302173548965712], orientation_wxyz: [-0.17966101954308902, -0.5689427302836308, -0.3563653336038475, 0.7190478681698208]}
    motion: {type: static}
  - id: "static_571"
    shape: {type: sphere, radius: 0.5412763871065603}
    pose: {position: [32.23087482409288, 0.19592202603251607, 2.8833014591843567], orientation_wxyz: [0.30915756403997735, 0.6753305847873396, 0.6494268410576611, 0.16307967366144777]}
    motion: {type: static}
  - id: "static_572"
    shape: {type: sphere, radius: 0.47430286714412856}
    pose: {position: [46.827856725841144, 7.31432936912196, 1.0125071784723805], orientation_wxyz: [0.5751750734312581, -0.41237907163088944, 0.5801412000735848, 0.4031790224718711]}
    motion: {type: static}
  - id: "static_573"
    shape: {type: sphere, radius: 0.6388275949854005}
    pose: {position: [40.98382410563737, -6.1106367026601305, 5.2469460366872935], orientation_wxyz: [0.11686182475112805, -0.5987640234316532, -0.49460204831638327, 0.6190264711310924]}
    motion: {type: static}
  - id: "static_574"
    shape: {type: sphere, radius: 1.1803473452245365}
    pose: {position: [31.844437242779414, -3.8990423051053824, 5.528094929909533], orientation_wxyz: [0.5548680760701179, 0.6937290915764162, -0.32346351589256894, 0.3259336121746631]}
    motion: {type: static}
  - id: "static_575"
    shape: {type: sphere, radius: 0.16660480649958775}
    pose: {position: [47.37625012588213, 5.728363442953324, 0.435439703447843], orientation_wxyz: [0.5004207490917322, -0.3288655644490472, 0.7821223645499535, 0.1723691424497692]}
    motion: {type: static}
  - id: "static_576"
    shape: {type: sphere, radius: 1.12651884718625}
    pose: {position: [37.3849426624995, 3.1750735662010747, 6.391041202272607], orientation_wxyz: [0.5647172121179953, 0.44567986216740596, 0.4861732519890457, -0.4960841660913165]}
    motion: {type: static}
  - id: "static_577"
    shape: {type: sphere, radius: 0.3100312817593401}
    pose: {position: [16.776881684791462, 3.4172046187523524, 8.431866018719422], orientation_wxyz: [0.7072687013833576, 0.07730107681630594, -0.6973577345651653, 0.08653159890282336]}
    motion: {type: static}
  - id: "static_578"
    shape: {type: sphere, radius: 1.2811661712920797}
    pose: {position: [44.150869853369485, -9.01115852103818, 6.86522326860989], orientation_wxyz: [0.6767770891034881, -0.47403960705130843, -0.2726831211039281, -0.49285204481291434]}
    motion: {type: static}
  - id: "static_579"
    shape: {type: sphere, radius: 1.3528522321480478}
    pose: {position: [49.22195775909439, 5.80351642690033, 0.9612566799958122], orientation_wxyz: [0.6134061758187355, -0.5473224415644783, 0.05339612683116107, -0.5668508287607625]}
    motion: {type: static}
  - id: "static_580"
    shape: {type: sphere, radius: 1.1040477506153072}
    pose: {position: [6.859129051216963, -4.056449306051302, 3.876804097357005], orientation_wxyz: [0.6982913154979161, 0.02527174027510068, 0.7143891542102355, -0.03739938756773628]}
    motion: {type: static}
  - id: "static_581"
    shape: {type: sphere, radius: 0.4817967783686727}
    pose: {position: [43.2919631952523, 9.14700235847123, 1.9588465706910352], orientation_wxyz: [0.6166767804312427, -0.4451109901258291, 0.5149916660351936, 0.39543588463928836]}
    motion: {type: static}
  - id: "static_582"
    shape: {type: sphere, radius: 0.468874753437093}
    pose: {position: [38.53806362482171, 5.736623369067495, 8.124811613820194], orientation_wxyz: [0.6256149709585345, -0.6449928360971517, 0.06129706646326816, -0.4345489835897704]}
    motion: {type: static}
  - id: "static_583"
    shape: {type: sphere, radius: 0.7695260609605489}
    pose: {position: [21.33009244319824, -8.040111986048903, 5.847764139222268], orientation_wxyz: [0.8006470773508706, 0.10431054155063814, 0.18460184245738978, -0.5603621402381308]}
    motion: {type: static}
  - id: "static_584"
    shape: {type: sphere, radius: 0.5279833564990468}
    pose: {position: [26.9724417701951, -4.344561984922346, 8.394171928265314], orientation_wxyz: [0.23867484572059672, -0.031044135433409517, 0.7693570458970665, -0.5917434542130402]}
    motion: {type: static}
  - id: "static_585"
    shape: {type: sphere, radius: 1.0626747592922772}
    pose: {position: [0.4523819937508611, -5.187962014782393, 0.7657658176691784], orientation_wxyz: [-0.17698809076891042, -0.6355140920519466, 0.33233088426753926, -0.6740572957036525]}
    motion: {type: static}
  - id: "static_586"
    shape: {type: sphere, radius: 1.3618652016303134}
    pose: {position: [55.13333209116347, 4.79150522041407, 6.58134149500126], orientation_wxyz: [0.1848396007265373, -0.4278346560220264, -0.38136000523001723, 0.7983460249294974]}
    motion: {type: static}
  - id: "static_587"
    shape: {type: sphere, radius: 0.732854490417259}
    pose: {position: [33.29223515915917, -1.5430224964507708, 2.8341810874639792], orientation_wxyz: [0.5316553401674936, -0.521360820933806, 0.5786720617611337, 0.3326621989402061]}
    motion: {type: static}
  - id: "static_588"
    shape: {type: sphere, radius: 0.3903273842033793}
    pose: {position: [52.228152916378725, -6.085823830569557, 9.664364378153609], orientation_wxyz: [0.4857564627347184, -0.5053375111707205, 0.7130981320625213, 0.012872946988896572]}
    motion: {type: static}
  - id: "static_589"
    shape: {type: sphere, radius: 0.6285983882609429}
    pose: {position: [49.50686647558407, -3.853790822254708, 8.203987457994668], orientation_wxyz: [0.8054628249130645, 0.16858963175383934, -0.2685639465186156, 0.5006801178182705]}
    motion: {type: static}
  - id: "static_590"
    shape: {type: sphere, radius: 0.7248281428190195}
    pose: {position: [16.630799766330973, -4.502829252468825, 9.435890966031339], orientation_wxyz: [0.3900753969201064, -0.66957874385914, 0.10210787634362284, 0.6237623522450142]}
    motion: {type: static}
  - id: "static_591"
    shape: {type: sphere, radius: 1.0826965000416353}
    pose: {position: [55.570666873721656, 0.06732433470530808, 0.5411331716498846], orientation_wxyz: [0.3659749505650849, 0.8993995596111517, -0.06197227078873513, 0.23087270385092734]}
    motion: {type: static}
  - id: "static_592"
    shape: {type: sphere, radius: 0.8956654080936942}
    pose: {position: [4.363617327983517, -0.9417626067385321, 0.8668449881796247], orientation_wxyz: [0.435687254282921, 0.5072520300401478, -0.06380330488710495, -0.7408111316395302]}
    motion: {type: static}
  - id: "static_593"
    shape: {type: sphere, radius: 0.5213342246521171}
    pose: {position: [32.11260289260994, -7.23118205092574, 1.3785462403722792], orientation_wxyz: [0.07901427237330534, 0.12435695112485719, -0.8626237832664704, -0.48391352741092997]}
    motion: {type: static}
  - id: "static_594"
    shape: {type: sphere, radius: 0.4913823929530675}
    pose: {position: [26.88169171959925, 9.762690003340879, 2.906840878755074], orientation_wxyz: [0.7539004097820132, -0.367619744028046, 0.10887951723167122, 0.5335120867034455]}
    motion: {type: static}
  - id: "static_595"
    shape: {type: sphere, radius: 1.0989457942770766}
    pose: {position: [27.137240702361783, 5.032078960173141, 1.9152368825197486], orientation_wxyz: [0.9270431876350225, -0.23406075099373966, 0.11689310607688991, 0.2685935495417565]}
    motion: {type: static}
  - id: "static_596"
    shape: {type: sphere, radius: 1.4812611918538592}
    pose: {position: [15.309905199830078, -5.015811417447987, 5.103822362401252], orientation_wxyz: [0.5796849546292684, -0.5338513504766871, -0.21821870871923052, -0.575628946575476]}
    motion: {type: static}
  - id: "static_597"
    shape: {type: sphere, radius: 1.0904042424781624}
    pose: {position: [15.168034246892857, -9.598079080946027, 8.219814608416401], orientation_wxyz: [0.49374390644576455, -0.17811759503391292, -0.011694465006049759, 0.8510900755356234]}
    motion: {type: static}
  - id: "static_598"
    shape: {type: sphere, radius: 0.8552899127802976}
    pose: {position: [22.901180769013134, 6.66306242024968, 5.954796887513356], orientation_wxyz: [0.23247196656316463, -0.8492465668644577, 0.47395631865585697, -0.010122323714190667]}
    motion: {type: static}
  - id: "static_599"
    shape: {type: sphere, radius: 0.6009069338355839}
    pose: {position: [25.002441272165473, 9.592702903764547, 6.2121009286071285], orientation_wxyz: [0.8640658967148455, 0.23833621125451174, 0.12696829041290128, 0.42481175803977]}
    motion: {type: static}
  - id: "static_600"
    shape: {type: sphere, radius: 1.4496349892758127}
    pose: {position: [14.805870888799184, -0.04085460999078094, 0.42582005858713856], orientation_wxyz: [-0.4830423181804052, 0.4087813875901112, 0.7185961431920184, 0.28842239683554377]}
    motion: {type: static}
  - id: "static_601"
    shape: {type: sphere, radius: 0.467328989422113}
    pose: {position: [50.573754256861015, -2.1973822489303396, 5.401108225407477], orientation_wxyz: [0.7207334490588304, -0.3227656135843012, 0.4914276477258534, -0.3672390517713857]}
    motion: {type: static}
  - id: "static_602"
    shape: {type: sphere, radius: 0.6194676410724783}
    pose: {position: [56.948360403364795, 5.265513830952681, 8.932501119045716], orientation_wxyz: [0.734762776541303, 0.38922045229826363, -0.4704156396457617, -0.2955338012795139]}
    motion: {type: static}
  - id: "static_603"
    shape: {type: sphere, radius: 1.120859196141507}
    pose: {position: [57.68929563931915, 0.5488490478897212, 9.981819710137964], orientation_wxyz: [0.6678525427691253, 0.6007856920495003, 0.4197341666401985, 0.1298181909451635]}
    motion: {type: static}
  - id: "static_604"
    shape: {type: sphere, radius: 1.1261072353883157}
    pose: {position: [26.06377123578038, 6.661412554594921, 7.548224466628536], orientation_wxyz: [0.23949156354426657, 0.48867699920154306, -0.1103198317164862, 0.8316658681060225]}
    motion: {type: static}
  - id: "static_605"
    shape: {type: sphere, radius: 0.2671953646706312}
    pose: {position: [43.497036790070176, -0.3454029030708128, 6.769163899774794], orientation_wxyz: [0.5716168267197193, 0.028281598701075175, -0.8184186349755449, 0.05143240720164208]}
    motion: {type: static}
  - id: "static_606"
    shape: {type: sphere, radius: 0.3704693423379354}
    pose: {position: [43.512236113124445, -0.8466256958707863, 3.3929884474150374], orientation_wxyz: [0.5520602497582696, -0.7159855526220658, -0.041012332908755084, -0.4253376983323883]}
    motion: {type: static}
  - id: "static_607"
    shape: {type: sphere, radius: 0.3348332426107633}
    pose: {position: [39.718779518053, -1.5707431517837875, 2.874335530916504], orientation_wxyz: [0.1378541788657249, 0.4663456326610627, 0.07686785897231539, 0.8704075531176313]}
    motion: {type: static}
  - id: "static_608"
    shape: {type: sphere, radius: 1.031647945908752}
    pose: {position: [9.682880883528833, 9.62202471944926, 0.3345423832659544], orientation_wxyz: [0.6379930253811875, 0.4907685966639461, -0.5755287699596383, 0.14449124209517372]}
    motion: {type: static}
  - id: "static_609"
    shape: {type: sphere, radius: 0.24518644033656956}
    pose: {position: [41.603550192555154, -1.8403610079006523, 1.2321084592403475], orientation_wxyz: [0.3667771807916804, -0.6845622854021279, 0.5830242109041015, 0.238603743799573]}
    motion: {type: static}
  - id: "static_610"
    shape: {type: sphere, radius: 0.5885631368608357}
    pose: {position: [41.44067436246092, 2.056245456702719, 1.8599565436467802], orientation_wxyz: [0.23764070039709057, -0.11099637189020388, -0.004076645254193257, -0.9649819085897223]}
    motion: {type: static}
  - id: "static_611"
    shape: {type: sphere, radius: 0.44488642862052596}
    pose: {position: [50.98627471217984, -5.343973277624807, 2.888334116698438], orientation_wxyz: [0.996264469873061, 0.020399824046244505, 0.07035413176078954, 0.04573018031471475]}
    motion: {type: static}
  - id: "static_612"
    shape: {type: sphere, radius: 0.1876785081423183}
    pose: {position: [12.862504382647376, -6.12237445428832, 9.901252031353465], orientation_wxyz: [0.606477266286767, -0.08817047997707966, 0.7592129143270889, -0.21910509500445174]}
    motion: {type: static}
  - id: "static_613"
    shape: {type: sphere, radius: 0.9624176575762221}
    pose: {position: [15.729757263696769, -0.38453284788258557, 5.254860680273767], orientation_wxyz: [0.03590815565911423, 0.4429450298180953, -0.6774373604142278, -0.5861645909056697]}
    motion: {type: static}
  - id: "static_614"
    shape: {type: sphere, radius: 0.6075091458097119}
    pose: {position: [26.25714214583175, -4.318467703542499, 2.336839350042277], orientation_wxyz: [0.4277446043345918, 0.1532492612967815, 0.7060758953245531, -0.5431445916293973]}
    motion: {type: static}
  - id: "static_615"
    shape: {type: sphere, radius: 0.5255423031046232}
    pose: {position: [35.41310828076388, -6.119512759887835, 0.6061984894532935], orientation_wxyz: [-0.4705302399069287, 0.14725704027036352, 0.8609509040508426, 0.12522059829747414]}
    motion: {type: static}
  - id: "static_616"
    shape: {type: sphere, radius: 1.015113630376945}
    pose: {position: [30.573110937806632, -1.6075406387758306, 1.6468895228163727], orientation_wxyz: [0.6591158875630504, -0.25101665673782564, 0.2860321066316286, 0.6486466825460604]}
    motion: {type: static}
  - id: "static_617"
    shape: {type: sphere, radius: 1.1874790904927013}
    pose: {position: [42.4940412040789, -4.821603351114041, 9.24436778728689], orientation_wxyz: [0.22419804756013195, 0.044109767637544844, -0.6661934296367763, -0.7099125848849113]}
    motion: {type: static}
  - id: "static_618"
    shape: {type: sphere, radius: 0.1571437380888967}
    pose: {position: [52.20851643993671, 0.046204112606162084, 4.7294616170126424], orientation_wxyz: [0.31419135625211914, 0.36151858153116484, 0.4812089614355004, -0.7341839294742942]}
    motion: {type: static}
  - id: "static_619"
    shape: {type: sphere, radius: 1.1047267956448001}
    pose: {position: [11.301850551721135, 8.464745468945821, 7.659894796521007], orientation_wxyz: [0.2663316241878531, 0.3059904314036024, 0.7492036549901474, 0.523575405453982]}
    motion: {type: static}
  - id: "static_620"
    shape: {type: sphere, radius: 0.1990531476889985}
    pose: {position: [24.898251997357924, 0.5232527829594353, 9.398321545077039], orientation_wxyz: [0.5454401835431779, 0.5869207695219991, -0.16695025457047982, 0.5745838746248808]}
    motion: {type: static}
  - id: "static_621"
    shape: {type: sphere, radius: 0.25959401650444497}
    pose: {position: [18.856145925878987, 3.156832608772877, 2.8098350341919973], orientation_wxyz: [0.7735420565539592, 0.33453158222952467, -0.34450486760228827, -0.4135670482903733]}
    motion: {type: static}
  - id: "static_622"
    shape: {type: sphere, radius: 0.963562489355671}
    pose: {position: [44.953143396552775, -6.983489234178113, 3.696655161670953], orientation_wxyz: [-0.23547645797169864, -0.58551447383408, -0.6861272088766279, 0.36187441455713826]}
    motion: {type: static}
  - id: "static_623"
    shape: {type: sphere, radius: 0.11565521751651706}
    pose: {position: [43.31024745275264, -9.163561975032056, 1.0709126392469293], orientation_wxyz: [0.43519684545602644, 0.38731469184473294, 0.04217105508030572, 0.8116727402714451]}
    motion: {type: static}
  - id: "static_624"
    shape: {type: sphere, radius: 1.090394927003558}
    pose: {position: [6.014220527121321, 7.355464850778578, 4.672843896020229], orientation_wxyz: [-0.5127588716324726, 0.38374390702853145, -0.6755803024338451, -0.3652536219451703]}
    motion: {type: static}
  - id: "static_625"
    shape: {type: sphere, radius: 1.2436935143741834}
    pose: {position: [37.37413447246583, 0.11590470664459929, 3.397251541256956], orientation_wxyz: [0.6714722703907918, -0.17616250852142526, 0.6487641584846939, 0.311764057186394]}
    motion: {type: static}
  - id: "static_626"
    shape: {type: sphere, radius: 1.1446072493422534}
    pose: {position: [51.65780819605738, -2.615280404231461, 9.865584639890418], orientation_wxyz: [0.46692635885546796, -0.16803789510123684, -0.8594231224204651, 0.1230241352945787]}
    motion: {type: static}
  - id: "static_627"
    shape: {type: sphere, radius: 0.774109322381875}
    pose: {position: [30.81310686242757, -0.034420301121718566, 6.502453737329316], orientation_wxyz: [0.4621406274833385, 0.34350201844997347, 0.8168132783619937, -0.03533372385742373]}
    motion: {type: static}
  - id: "static_628"
    shape: {type: sphere, radius: 1.3664321720855168}
    pose: {position: [35.64604777938117, 1.419299361964402, 8.184996833080406], orientation_wxyz: [0.280491046170193, 0.9103134118784375, 0.23050165892215596, 0.19880455328468405]}
    motion: {type: static}
  - id: "static_629"
    shape: {type: sphere, radius: 0.24464468045359844}
    pose: {position: [33.26790483339087, 0.3583222508512218, 1.2423212249550264], orientation_wxyz: [0.700322144945611, -0.45899940029690367, 0.4610243320254031, 0.2938111793420939]}
    motion: {type: static}
  - id: "static_630"
    shape: {type: sphere, radius: 0.07751437234914582}
    pose: {position: [24.007050442899573, 6.804426228110554, 9.692005831655727], orientation_wxyz: [0.29815635164287246, -0.8535224912188424, 0.40461139517896627, 0.13744732027188858]}
    motion: {type: static}
  - id: "static_631"
    shape: {type: sphere, radius: 0.4257599968002827}
    pose: {position: [56.06708767370382, 7.156096618618633, 0.05636785761101826], orientation_wxyz: [0.3543574079228972, 0.24275410420235022, -0.8998948790295311, -0.07543526389895748]}
    motion: {type: static}
  - id: "static_632"
    shape: {type: sphere, radius: 1.0361488224757818}
    pose: {position: [43.70022209894443, -1.3024103051870917, 9.833038128903947], orientation_wxyz: [0.3633112468249101, -0.7457687769255521, -0.3539993138968604, -0.43187770844771234]}
    motion: {type: static}
  - id: "static_633"
    shape: {type: sphere, radius: 1.0207364420216156}
    pose: {position: [52.149703950297756, -5.724057456123878, 8.598827056029165], orientation_wxyz: [0.45735803300495415, -0.5996457037643829, -0.6227998688092735, -0.20825221010570122]}
    motion: {type: static}
  - id: "static_634"
    shape: {type: sphere, radius: 0.132124992528391}
    pose: {position: [52.5006930585588, 1.5782944108341859, 2.066477854813493], orientation_wxyz: [0.8622716785384896, -0.25377779343933377, 0.4304404821953661, 0.08249469822297265]}
    motion: {type: static}
  - id: "static_635"
    shape: {type: sphere, radius: 0.5277108673696765}
    pose: {position: [40.10862681767105, -9.571599993017728, 3.1612999252309057], orientation_wxyz: [0.023486696661107337, 0.9917210034821784, 0.11456008553300666, -0.053045387499010464]}
    motion: {type: static}
  - id: "static_636"
    shape: {type: sphere, radius: 1.4902517303625469}
    pose: {position: [24.545259436769175, 2.232831675970324, 9.285477381018206], orientation_wxyz: [0.75345039390843, -0.5608680121866019, -0.1922761190950647, -0.2841997024115642]}
    motion: {type: static}
  - id: "static_637"
    shape: {type: sphere, radius: 1.1133189839178799}
    pose: {position: [37.45774828733298, 8.353967653235301, 5.391882608126519], orientation_wxyz: [0.8193865815719251, 0.2769229841796066, -0.17233142814981736, 0.47140340436273936]}
    motion: {type: static}
  - id: "static_638"
    shape: {type: sphere, radius: 0.34792821588716794}
    pose: {position: [56.46679516458135, -1.8237488915717002, 6.6145379462534635], orientation_wxyz: [-0.3586443909556888, -0.3645881889076297, -0.8413103381422378, 0.17506161281123594]}
    motion: {type: static}
  - id: "static_639"
    shape: {type: sphere, radius: 1.1676018746431163}
    pose: {position: [53.18032387570709, -1.9576725313336407, 4.137084117796878], orientation_wxyz: [0.6668269857986713, 0.36351960071874745, -0.4384340631456237, -0.48059426045008086]}
    motion: {type: static}
  - id: "static_640"
    shape: {type: sphere, radius: 0.7142408235403367}
    pose: {position: [35.675038277794236, 3.968732176069798, 0.537919285541858], orientation_wxyz: [0.8029095377975013, -0.5355786257727898, -0.2616757557041165, 0.004196260932373755]}
    motion: {type: static}
  - id: "static_641"
    shape: {type: sphere, radius: 0.8359642944889397}
    pose: {position: [38.05247106779166, -7.821322964205317, 0.7057163941517985], orientation_wxyz: [0.26931584135791453, -0.6148552761768588, -0.4952881830946198, 0.5514631289923088]}
    motion: {type: static}
  - id: "static_642"
    shape: {type: sphere, radius: 1.2934672554598334}
    pose: {position: [29.204796228854384, 9.788017786115361, 1.0702791142949397], orientation_wxyz: [0.5610476797425158, 0.0543574558144336, -0.4609636047248624, -0.6854074140042418]}
    motion: {type: static}
  - id: "static_643"
    shape: {type: sphere, radius: 1.1902180829654354}
    pose: {position: [51.24626124015195, -7.755344465053822, 5.851080971715792], orientation_wxyz: [0.8253755693280509, 0.2785941463737881, 0.48763481235237194, -0.05790303053142504]}
    motion: {type: static}
  - id: "static_644"
    shape: {type: sphere, radius: 1.0841993928048732}
    pose: {position: [44.98999820291855, -5.376734908069425, 5.442763366681013], orientation_wxyz: [0.7054831115442994, 0.08379462376130759, -0.6250940676778968, -0.3233101404354273]}
    motion: {type: static}
  - id: "static_645"
    shape: {type: sphere, radius: 0.2379040443802628}
    pose: {position: [28.69612771514068, -0.8779073002360391, 4.124680990341424], orientation_wxyz: [0.8252171932669331, -0.2409289078620394, 0.24857238967438972, -0.4462976723943489]}
    motion: {type: static}
  - id: "static_646"
    shape: {type: sphere, radius: 0.44514291598961686}
    pose: {position: [59.11479161851949, -5.8598369269704715, 9.751314396148873], orientation_wxyz: [0.060901251970156, 0.3793815016872026, 0.8011848962792184, 0.4587629841869207]}
    motion: {type: static}
  - id: "static_647"
    shape: {type: sphere, radius: 1.1283365776941168}
    pose: {position: [34.98179227868694, 6.890932690756337, 6.650486347995111], orientation_wxyz: [-0.49547006654583703, 0.2666799559413896, -0.7881567351824067, -0.2493996291953381]}
    motion: {type: static}
  - id: "static_648"
    shape: {type: sphere, radius: 0.9044750330221667}
    pose: {position: [0.07112075808444418, 9.68818228101405, 3.9656879773878027], orientation_wxyz: [0.8423413102186658, -0.21675930250650338, -0.4927811706631746, 0.02536217096044463]}
    motion: {type: static}
  - id: "static_649"
    shape: {type: sphere, radius: 0.44883786025259487}
    pose: {position: [42.14077753270137, -5.560962659102078, 0.3005452325652569], orientation_wxyz: [0.07959178426890967, 0.5495317809789715, 0.7877320152269346, 0.2667550219911209]}
    motion: {type: static}
  - id: "static_650"
    shape: {type: sphere, radius: 0.9167536569459073}
    pose: {position: [22.15112714983797, 8.200834988921876, 5.2710557590043], orientation_wxyz: [-0.3450428761330737, 0.5412639663447821, 0.6982293273146649, 0.3169456402038703]}
    motion: {type: static}
  - id: "static_651"
    shape: {type: sphere, radius: 0.6066627868947577}
    pose: {position: [38.13224251026447, -8.634180340263581, 3.5239979062711257], orientation_wxyz: [0.6334701297426957, -0.12664471037737712, -0.6148013603934483, -0.45243341975982265]}
    motion: {type: static}
  - id: "static_652"
    shape: {type: sphere, radius: 1.3802123160437687}
    pose: {position: [0.49876430057853804, -7.5983042766664965, 0.7396858398226802], orientation_wxyz: [0.5689870579671689, 0.7138920189596918, 0.24767889211061078, -0.3244488858578204]}
    motion: {type: static}
  - id: "static_653"
    shape: {type: sphere, radius: 0.7070600248364074}
    pose: {position: [2.2642607227601452, 5.531419276061026, 1.8507411630220194], orientation_wxyz: [0.6705087714439456, -0.11562653207225032, -0.6066250641774106, 0.4111624058804845]}
    motion: {type: static}
  - id: "static_654"
    shape: {type: sphere, radius: 0.3019439944423575}
    pose: {position: [7.247900920265331, 5.9487829598953965, 3.0676895122957504], orientation_wxyz: [0.16019998761497112, 0.9415851859999541, 0.10352474204452553, 0.27755347098930216]}
    motion: {type: static}
  - id: "static_655"
    shape: {type: sphere, radius: 0.9925718730591132}
    pose: {position: [6.379140700043653, 8.60591941127883, 6.9200560384742165], orientation_wxyz: [-0.2759989493662845, 0.37479761869931777, -0.8738796552272958, -0.14030564188887948]}
    motion: {type: static}
  - id: "static_656"
    shape: {type: sphere, radius: 0.26083747733603935}
    pose: {position: [25.481068399860273, 3.425837220706425, 2.2044865657490345], orientation_wxyz: [0.6466322767325786, -0.5677943252638397, -0.1778211637872995, 0.47734257781508793]}
    motion: {type: static}
  - id: "static_657"
    shape: {type: sphere, radius: 0.8819300028641242}
    pose: {position: [6.704672965734273, 8.235790316910329, 0.3891157682804214], orientation_wxyz: [0.2437473828473629, -0.6660279475956208, 0.22672157381214703, 0.6675262649100551]}
    motion: {type: static}
  - id: "static_658"
    shape: {type: sphere, radius: 0.6344813288646328}
    pose: {position: [12.627821915959029, -4.743956147468564, 8.784341094280117], orientation_wxyz: [-0.23100854627179632, -0.5907961081397214, -0.3536594654019449, 0.6874008966301692]}
    motion: {type: static}
  - id: "static_659"
    shape: {type: sphere, radius: 0.1828976105043092}
    pose: {position: [1.9867373472239058, 7.065696893977741, 8.892943448634314], orientation_wxyz: [0.159366176829741, 0.10748049979114899, -0.7797069897194469, 0.5959088638625498]}
    motion: {type: static}
  - id: "static_660"
    shape: {type: sphere, radius: 0.609719250939054}
    pose: {position: [6.462426119296715, -8.89123717256211, 8.141076126201366], orientation_wxyz: [0.2331192264458511, 0.4421111080608014, -0.010073310189242263, -0.8660783583558533]}
    motion: {type: static}
  - id: "static_661"
    shape: {type: sphere, radius: 1.1232060152295509}
    pose: {position: [32.21924880081204, 2.4828844482162857, 1.430766353347549], orientation_wxyz: [0.7791691089304374, -0.5293698732429312, 0.21828244717520295, -0.25498198023883145]}
    motion: {type: static}
  - id: "static_662"
    shape: {type: sphere, radius: 1.2631988373674916}
    pose: {position: [24.353434066868385, -8.948331445062017, 8.586117876053347], orientation_wxyz: [0.313229663601305, 0.33215867258938053, -0.06912210030526886, 0.8870061608090795]}
    motion: {type: static}
  - id: "static_663"
    shape: {type: sphere, radius: 0.41270775548154087}
    pose: {position: [8.923884904248048, 0.9722888219553933, 9.632638789568155], orientation_wxyz: [0.32393932972023304, -0.49726832582845365, 0.3803099886323711, 0.7093319641286573]}
    motion: {type: static}
  - id: "static_664"
    shape: {type: sphere, radius: 0.431152256436341}
    pose: {position: [18.555661474778745, 8.873729364893606, 1.5311429018514011], orientation_wxyz: [0.7842265266325703, -0.2715134302417098, -0.13745674593282065, -0.5407169824610234]}
    motion: {type: static}
  - id: "static_665"
    shape: {type: sphere, radius: 0.6789337672665521}
    pose: {position: [21.811941493125346, 4.812652770185865, 1.4874549897320666], orientation_wxyz: [0.3124361874487532, 0.851412498656049, -0.4209444212970077, 0.016916857972992444]}
    motion: {type: static}
  - id: "static_666"
    shape: {type: sphere, radius: 0.18270605786136318}
    pose: {position: [28.115020162797666, -9.274345342849742, 7.095445158545049], orientation_wxyz: [0.26809964827565896, 0.022167244559227, 0.8078430709562656, -0.5244242219530573]}
    motion: {type: static}
  - id: "static_667"
    shape: {type: sphere, radius: 0.7100933159931706}
    pose: {position: [59.07430804206428, 1.6468269648532932, 9.099562296601007], orientation_wxyz: [0.7181588948248221, -0.24072396902803786, 0.5864406729035082, 0.28703154823792254]}
    motion: {type: static}
  - id: "static_668"
    shape: {type: sphere, radius: 1.2403834881932285}
    pose: {position: [4.030734915012168, 6.5360376394812505, 4.770871645259621], orientation_wxyz: [0.8756336635176115, 0.32774370305786693, 0.31761820657053186, -0.15801400974458632]}
    motion: {type: static}
  - id: "static_669"
    shape: {type: sphere, radius: 0.26001210863807744}
    pose: {position: [3.3330780708112018, 9.762866878259008, 4.463260277904139], orientation_wxyz: [0.6868920922836688, 0.2504934067136168, -0.24909622099107884, 0.6351246959764154]}
    motion: {type: static}
  - id: "static_670"
    shape: {type: sphere, radius: 0.5539273486004206}
    pose: {position: [46.82266078584693, 0.45911457306907977, 5.58406280074132], orientation_wxyz: [0.21057931927909862, -0.44619517009147314, -0.7713596826586508, 0.4019582819743092]}
    motion: {type: static}
  - id: "static_671"
    shape: {type: sphere, radius: 0.5104288737178159}
    pose: {position: [17.965860436801616, -5.495694306071082, 2.33624246437522], orientation_wxyz: [0.8787701527828323, 0.42679084040875276, -0.13030935987921316, -0.1692101292745139]}
    motion: {type: static}
  - id: "static_672"
    shape: {type: sphere, radius: 0.7010361017180534}
    pose: {position: [17.27362949190018, 5.682805549082479, 4.973505936562934], orientation_wxyz: [-0.15200421109822038, -0.3961004877280051, 0.8656780383113948, -0.2657078422165582]}
    motion: {type: static}
  - id: "static_673"
    shape: {type: sphere, radius: 0.108741301962817}
    pose: {position: [4.366156292589762, 2.8035785275725758, 9.473426601951164], orientation_wxyz: [-0.025982773029633997, 0.09989308643709696, 0.5670640748310678, 0.817180886844367]}
    motion: {type: static}
  - id: "static_674"
    shape: {type: sphere, radius: 1.1947743915345337}
    pose: {position: [35.0286713301203, -1.742781321660594, 7.614701198818709], orientation_wxyz: [0.06842231962081595, 0.7364389205074379, 0.05597284931632227, -0.6707034685156764]}
    motion: {type: static}
  - id: "static_675"
    shape: {type: sphere, radius: 1.3154145890953572}
    pose: {position: [7.847937437569305, -3.4752425496815516, 8.67801382805372], orientation_wxyz: [-0.30890950898206093, -0.5623387877371953, 0.5340188739757671, -0.5506122458721541]}
    motion: {type: static}
  - id: "static_676"
    shape: {type: sphere, radius: 0.9054364779086082}
    pose: {position: [53.213545568264756, 0.006065998355744284, 5.699304025283717], orientation_wxyz: [0.9647469462001598, 0.15744043352109163, 0.21047874707452807, -0.013211234616560024]}
    motion: {type: static}
  - id: "static_677"
    shape: {type: sphere, radius: 1.4431155884890265}
    pose: {position: [10.893505446521903, 1.3470426863025686, 4.173952518163688], orientation_wxyz: [0.21395656572244462, -0.6292580268261556, 0.31632620278561774, -0.6769007734449287]}
    motion: {type: static}
  - id: "static_678"
    shape: {type: sphere, radius: 0.3285023444866287}
    pose: {position: [35.69874588740381, 0.5987447726276596, 3.968338052417174], orientation_wxyz: [0.6642707363032913, 0.60008316578217, -0.2434104113452861, 0.37335767661138386]}
    motion: {type: static}
  - id: "static_679"
    shape: {type: sphere, radius: 1.2260462996528407}
    pose: {position: [12.97688024099106, 8.781972871484836, 5.946997618528648], orientation_wxyz: [0.7929014201944603, 0.16584654588599476, 0.523654172828444, -0.26379645249822964]}
    motion: {type: static}
  - id: "static_680"
    shape: {type: sphere, radius: 0.6738182742696183}
    pose: {position: [49.856811629633974, 0.5296845341292524, 4.120666403861506], orientation_wxyz: [0.16739589112362413, -0.829038218089098, 0.3029730497951938, -0.4391828544927271]}
    motion: {type: static}
  - id: "static_681"
    shape: {type: sphere, radius: 0.17542819049199432}
    pose: {position: [26.439691185632682, 1.8768529739432225, 0.3547281511866751], orientation_wxyz: [0.8563721011492754, 0.3306642413865675, -0.14271364272612264, 0.37002810706926226]}
    motion: {type: static}
  - id: "static_682"
    shape: {type: sphere, radius: 1.3793824103930477}
    pose: {position: [7.729699501528415, -4.481158727240064, 0.4970736087216532], orientation_wxyz: [-0.4615423819880789, -0.5097262381118163, 0.5999150609918413, -0.4089739739938249]}
    motion: {type: static}
  - id: "static_683"
    shape: {type: sphere, radius: 0.7679948003431937}
    pose: {position: [36.30941028460453, -8.968790734366294, 3.9323469878104533], orientation_wxyz: [0.007990274955013775, -0.04024224267793764, 0.9945605868935048, -0.09573900150116678]}
    motion: {type: static}
  - id: "static_684"
    shape: {type: sphere, radius: 0.9676725261089942}
    pose: {position: [58.9582639041699, -5.4039641834423024, 6.160438022476008], orientation_wxyz: [0.6628067216528888, -0.6519753713343971, -0.17166624000048142, 0.32580065523141943]}
    motion: {type: static}
  - id: "static_685"
    shape: {type: sphere, radius: 0.8240109540745306}
    pose: {position: [12.974364088378676, -6.699254048436707, 0.7546758435933776], orientation_wxyz: [0.6562186007147145, -0.6265149892020684, 0.3056975986857601, 0.28879940190193304]}
    motion: {type: static}
  - id: "static_686"
    shape: {type: sphere, radius: 1.3232694757888293}
    pose: {position: [0.12099238786024147, 5.3182107084273404, 7.067896722280052], orientation_wxyz: [0.2636430737814422, -0.461546193782066, 0.4633549296379048, -0.7090625147563597]}
    motion: {type: static}
  - id: "static_687"
    shape: {type: sphere, radius: 0.15813969036010814}
    pose: {position: [32.3746191246828, -4.358158516731356, 3.625715911960726], orientation_wxyz: [0.6310328760345927, -0.42530192720398197, 0.5939555223870907, 0.26102225480975283]}
    motion: {type: static}
  - id: "static_688"
    shape: {type: sphere, radius: 0.9838180640044061}
    pose: {position: [52.57361168355263, 8.57687733525217, 3.5970120459788046], orientation_wxyz: [0.5217806009168304, 0.20032758532527334, -0.48895781893870366, 0.6697268953561015]}
    motion: {type: static}
  - id: "static_689"
    shape: {type: sphere, radius: 0.44758872591362364}
    pose: {position: [32.556891088025075, -7.636958446124793, 8.164150073343155], orientation_wxyz: [0.36181023238649135, 0.6658977157542925, 0.646273813891555, -0.0894636539143816]}
    motion: {type: static}
  - id: "static_690"
    shape: {type: sphere, radius: 0.07715897994363652}
    pose: {position: [48.32743454432284, 5.648099130481562, 7.247545384782398], orientation_wxyz: [0.8992900725550884, -0.1471641742353173, -0.3555300751176327, 0.20789044449505478]}
    motion: {type: static}
  - id: "static_691"
    shape: {type: sphere, radius: 0.8697862304442063}
    pose: {position: [9.512758974175426, -7.068152950221598, 1.3395950115502098], orientation_wxyz: [0.5887632647051662, 0.5710847736315969, 0.1279232152122171, 0.5575443035935628]}
    motion: {type: static}
  - id: "static_692"
    shape: {type: sphere, radius: 1.3125951013363402}
    pose: {position: [49.73196506895446, 4.416663361588206, 1.7734931917084906], orientation_wxyz: [0.1318376922285892, 0.6169424475199624, -0.07467525816516121, 0.7722852097339976]}
    motion: {type: static}
  - id: "static_693"
    shape: {type: sphere, radius: 0.589677953850527}
    pose: {position: [25.3500287206645, -1.1368795465692259, 8.904757907088866], orientation_wxyz: [0.8002147151825484, -0.4609978440331543, 0.2765337674456251, -0.26583166264466196]}
    motion: {type: static}
  - id: "static_694"
    shape: {type: sphere, radius: 0.4144600046171364}
    pose: {position: [39.62394707986043, 0.5427189032792832, 8.321496379998505], orientation_wxyz: [0.02399241413900996, 0.350226995814725, -0.46692079209103177, -0.8116343939111121]}
    motion: {type: static}
  - id: "static_695"
    shape: {type: sphere, radius: 0.9106777699591012}
    pose: {position: [29.54957720662346, 9.261996122240863, 1.398920700550833], orientation_wxyz: [-0.16654090412582653, -0.3470512460704567, 0.812582121814519, -0.4376412402428612]}
    motion: {type: static}
  - id: "static_696"
    shape: {type: sphere, radius: 1.4366121765693813}
    pose: {position: [56.44482927462404, -9.674015745096717, 4.928264196958429], orientation_wxyz: [0.7157574144887761, 0.27803043654518755, -0.6183100798756872, -0.1675799662339033]}
    motion: {type: static}
  - id: "static_697"
    shape: {type: sphere, radius: 0.27256442628335215}
    pose: {position: [12.391669025718485, -7.814324354568736, 7.389965585312476], orientation_wxyz: [0.577420443742422, 0.444343864262005, -0.5751570569868576, 0.37193886761029704]}
    motion: {type: static}
  - id: "static_698"
    shape: {type: sphere, radius: 1.4269732719473276}
    pose: {position: [35.150513782137445, 3.5332029192605248, 2.3939117231643237], orientation_wxyz: [0.5041241920218835, 0.19005439411554173, 0.6066948685757332, -0.5845164349610125]}
    motion: {type: static}
  - id: "static_699"
    shape: {type: sphere, radius: 0.7988186508230414}
    pose: {position: [56.91909032547095, 7.015320364967071, 0.3221922539034894], orientation_wxyz: [0.374543188934764, -0.44309105013273076, -0.7881199787738478, -0.2055592857848105]}
    motion: {type: static}
  - id: "static_700"
    shape: {type: sphere, radius: 1.4304896493106152}
    pose: {position: [41.30493619553928, 2.0741054938100945, 0.8831040295410086], orientation_wxyz: [0.5813955331372935, -0.465980937581262, 0.613358759362455, 0.2619771596384697]}
    motion: {type: static}
  - id: "static_701"
    shape: {type: sphere, radius: 0.5086682089386949}
    pose: {position: [38.847318033303914, -5.586180555040272, 6.975590886656015], orientation_wxyz: [0.07220427557386704, -0.6038028623018203, -0.09416169573905667, -0.7882526378773036]}
    motion: {type: static}
  - id: "static_702"
    shape: {type: sphere, radius: 0.43351092125153107}
    pose: {position: [11.354214358187082, -0.22404464908356658, 2.126795228549442], orientation_wxyz: [0.33643741467862087, -0.21498542868547826, -0.6968195431387009, 0.5958470070053716]}
    motion: {type: static}
  - id: "static_703"
    shape: {type: sphere, radius: 0.32238046851460905}
    pose: {position: [6.884579122891356, 6.273471879861152, 8.820275134654356], orientation_wxyz: [0.48716932783378264, 0.764148662642984, 0.3813401061613052, -0.1825447639123178]}
    motion: {type: static}
  - id: "static_704"
    shape: {type: sphere, radius: 0.22590379277580497}
    pose: {position: [32.83031871527089, 8.991182689423088, 8.558719021094406], orientation_wxyz: [0.9349884989845907, -0.08216156289357979, -0.3265464435126603, 0.11141545933423887]}
    motion: {type: static}
  - id: "static_705"
    shape: {type: sphere, radius: 1.3911661068152301}
    pose: {position: [32.87241716541956, 2.3512488752150027, 7.569045785691486], orientation_wxyz: [-0.12763066108211032, 0.7022409684190445, -0.6055587949187846, -0.35194684616023414]}
    motion: {type: static}
  - id: "static_706"
    shape: {type: sphere, radius: 1.098505160644515}
    pose: {position: [6.453432321264209, -7.073237921662483, 0.8932179422052977], orientation_wxyz: [0.730890201155443, 0.3401929623971437, 0.5777703898093957, -0.1274740712847539]}
    motion: {type: static}
  - id: "static_707"
    shape: {type: sphere, radius: 0.2839238894310065}
    pose: {position: [56.510759042008715, 5.148444365228123, 1.9592549315834007], orientation_wxyz: [0.17221199106206458, 0.5477713764018242, 0.24926013402134412, 0.7798454557904099]}
    motion: {type: static}
  - id: "static_708"
    shape: {type: sphere, radius: 0.8216536750061848}
    pose: {position: [4.325335696725967, -8.142855197611256, 0.013445859061476106], orientation_wxyz: [0.09819427274339948, 0.38417870515273866, 0.35291099105118373, 0.8474776927464412]}
    motion: {type: static}
  - id: "static_709"
    shape: {type: sphere, radius: 0.4096677191302428}
    pose: {position: [20.829801083250405, 2.8591259715399, 5.374649496317012], orientation_wxyz: [0.4010939474685241, -0.6425720795927382, -0.39138824287923535, -0.5225323063389335]}
    motion: {type: static}
  - id: "static_710"
    shape: {type: sphere, radius: 1.0906993546938482}
    pose: {position: [17.158235294048595, -6.610101564807396, 8.702394762630462], orientation_wxyz: [-0.33260300101408846, 0.32823533762761276, 0.6724932786858857, 0.5739247311026219]}
    motion: {type: static}
  - id: "static_711"
    shape: {type: sphere, radius: 0.39001161854249455}
    pose: {position: [46.85412425274544, 9.910715502531534, 6.280127056111532], orientation_wxyz: [0.42123221988272597, 0.6338182028255733, 0.5754399529784218, -0.29951087328479914]}
    motion: {type: static}
  - id: "static_712"
    shape: {type: sphere, radius: 0.07753337201212464}
    pose: {position: [59.00770606518446, -8.704260353272801, 9.990954079707562], orientation_wxyz: [-0.09194299469956665, 0.7263994389132541, -0.5292499898235248, -0.4287012819481464]}
    motion: {type: static}
  - id: "static_713"
    shape: {type: sphere, radius: 1.0164047107986838}
    pose: {position: [16.534978264056893, 0.6369133076524225, 0.490864130412777], orientation_wxyz: [0.11757254097945986, -0.9689580128385598, -0.05478956860305584, 0.2104641777972523]}
    motion: {type: static}
  - id: "static_714"
    shape: {type: sphere, radius: 0.7444630069402929}
    pose: {position: [42.84247531279009, 8.696375618580415, 1.3210124693210956], orientation_wxyz: [0.26855816764922824, -0.1255154789739253, 0.9230759123822051, -0.24505761589184438]}
    motion: {type: static}
  - id: "static_715"
    shape: {type: sphere, radius: 0.3920668043410982}
    pose: {position: [20.29196275888378, -4.451689562178503, 8.44549587189912], orientation_wxyz: [0.4690774542934762, -0.8066032163038573, 0.2889375614055175, -0.2141790814502137]}
    motion: {type: static}
  - id: "static_716"
    shape: {type: sphere, radius: 0.30487776604939215}
    pose: {position: [56.60682804402237, 2.685326011039045, 5.33298845650095], orientation_wxyz: [0.7923966851463876, -0.42658724611646176, 0.07623659125953527, 0.4293236506097893]}
    motion: {type: static}
  - id: "static_717"
    shape: {type: sphere, radius: 0.8217107681676193}
    pose: {position: [45.36290623635935, 1.8705610499352723, 6.131876165500704], orientation_wxyz: [0.3921418822573123, 0.5117090458469031, -0.33047405220170656, -0.6893224915810653]}
    motion: {type: static}
  - id: "static_718"
    shape: {type: sphere, radius: 0.46696572410028997}
    pose: {position: [2.7028762566649367, -9.544831333648709, 0.3850947555088058], orientation_wxyz: [0.6484192067736286, 0.42284892779518957, -0.4248242170948141, 0.46933538234326133]}
    motion: {type: static}
  - id: "static_719"
    shape: {type: sphere, radius: 0.4626384450507301}
    pose: {position: [37.409779895380574, -9.295402881839905, 8.232123449823854], orientation_wxyz: [0.2174930880825488, 0.4775887775034861, -0.028038619888673427, -0.8507758529917153]}
    motion: {type: static}
  - id: "static_720"
    shape: {type: sphere, radius: 0.6527320209975955}
    pose: {position: [15.974792981509543, 8.170251954846293, 7.985857850284976], orientation_wxyz: [0.30863321679273786, 0.6251971493801339, -0.3113374685248843, 0.6457112687506996]}
    motion: {type: static}
  - id: "static_721"
    shape: {type: sphere, radius: 0.936301800899884}
    pose: {position: [45.59588295466629, -3.830686903886969, 8.28095181294983], orientation_wxyz: [-0.232416343002313, 0.6608905459376377, -0.3460322184350175, -0.6240737405151915]}
    motion: {type: static}
  - id: "static_722"
    shape: {type: sphere, radius: 1.2645646173790481}
    pose: {position: [27.380391507004838, 1.9127461929868161, 1.5568982716858415], orientation_wxyz: [-0.09574343739624845, -0.26335307990083057, -0.3611439688173244, 0.8894118187258188]}
    motion: {type: static}
  - id: "static_723"
    shape: {type: sphere, radius: 0.9683385331221456}
    pose: {position: [0.12309417780797194, -9.921293781072812, 9.111136560310143], orientation_wxyz: [0.15575066677852628, 0.8245014689358076, -0.12814245369227886, -0.5286951570446454]}
    motion: {type: static}
  - id: "static_724"
    shape: {type: sphere, radius: 1.040499068993332}
    pose: {position: [29.132936407520887, 0.03626509715411963, 7.583839883858934], orientation_wxyz: [0.18144700364275182, -0.635031537738482, -0.16623652339682707, -0.7322413189895135]}
    motion: {type: static}
  - id: "static_725"
    shape: {type: sphere, radius: 0.24969100764321567}
    pose: {position: [18.196136797540944, -0.9492202415535083, 8.57711913656334], orientation_wxyz: [0.3005873686117688, -0.706245512150016, -0.11337609194211351, -0.6308806322712307]}
    motion: {type: static}
  - id: "static_726"
    shape: {type: sphere, radius: 0.22336751716101683}
    pose: {position: [30.77917507836326, -4.483707017951792, 5.031630512605954], orientation_wxyz: [-0.057964364294989495, 0.3897907026126638, -0.6082224828612115, -0.6890346522278445]}
    motion: {type: static}
  - id: "static_727"
    shape: {type: sphere, radius: 0.07268227972062521}
    pose: {position: [11.102479877234906, -0.2777140742020716, 8.56774381289232], orientation_wxyz: [0.2736736015745516, 0.859340476375809, 0.1740449015570404, -0.39540495407292425]}
    motion: {type: static}
  - id: "static_728"
    shape: {type: sphere, radius: 0.6068253982044589}
    pose: {position: [17.03180990749398, 5.046522280194139, 9.565564250789269], orientation_wxyz: [0.5270167755230286, 0.43409748953154814, 0.0907580897681132, 0.7249659695746831]}
    motion: {type: static}
  - id: "static_729"
    shape: {type: sphere, radius: 1.1420842302878795}
    pose: {position: [46.34485467806336, -2.681998156663923, 0.15017858635864578], orientation_wxyz: [-0.031842083570861074, 0.3226970972355259, 0.8092526051830451, 0.4898600679317374]}
    motion: {type: static}
  - id: "static_730"
    shape: {type: sphere, radius: 0.707475796959599}
    pose: {position: [53.777715452219724, 8.711179491299912, 0.0006630984145739038], orientation_wxyz: [0.3148590458104079, 0.6244773039144698, 0.30775776094122426, -0.645117848728059]}
    motion: {type: static}
  - id: "static_731"
    shape: {type: sphere, radius: 1.4716936302134629}
    pose: {position: [2.5909557416965456, 4.988256841817073, 5.424638183958027], orientation_wxyz: [0.4999696319331233, -0.29748861327592296, -0.7644668446910806, 0.2777072838149706]}
    motion: {type: static}
  - id: "static_732"
    shape: {type: sphere, radius: 1.1527929998373327}
    pose: {position: [41.9192153961152, 4.200076841892377, 1.4310153150748095], orientation_wxyz: [0.9136259291191403, 0.3323168218543994, 0.1597979193870234, -0.1712244623684278]}
    motion: {type: static}
  - id: "static_733"
    shape: {type: sphere, radius: 0.2631296715538214}
    pose: {position: [18.474841028939355, 0.3444050050814269, 3.210246755328302], orientation_wxyz: [0.41224843627644925, 0.7364911081989108, 0.5066216190403109, -0.1759733202861641]}
    motion: {type: static}
  - id: "static_734"
    shape: {type: sphere, radius: 0.8603490630639729}
    pose: {position: [58.71434631495505, 4.411360738327092, 3.6548368859577662], orientation_wxyz: [0.7017436775453948, 0.3066349276272262, 0.2734533379642861, 0.5820258620888772]}
    motion: {type: static}
  - id: "static_735"
    shape: {type: sphere, radius: 0.07759653927679647}
    pose: {position: [48.82073949232452, -1.5189811755828515, 2.065133269073952], orientation_wxyz: [0.2842641784910017, -0.8038335099725661, 0.25727562769272605, -0.45481294667954875]}
    motion: {type: static}
  - id: "static_736"
    shape: {type: sphere, radius: 1.2892463747046654}
    pose: {position: [12.663159323801862, -4.016227176368452, 5.193338593246709], orientation_wxyz: [0.46247065772124174, -0.0890260342151703, 0.8405916227835133, -0.2675835938262678]}
    motion: {type: static}
  - id: "static_737"
    shape: {type: sphere, radius: 0.6257192157942367}
    pose: {position: [51.73760143873338, 3.9356227614216053, 7.867408485640977], orientation_wxyz: [0.5876980116440995, 0.6440887152853054, 0.0825779914847832, 0.48264028973349893]}
    motion: {type: static}
  - id: "static_738"
    shape: {type: sphere, radius: 0.240908588456678}
    pose: {position: [42.13802188823652, 7.903116069532324, 4.261859009319068], orientation_wxyz: [0.5446072697303481, -0.3170658962402294, -0.020147099686278425, -0.7761869836401969]}
    motion: {type: static}
  - id: "static_739"
    shape: {type: sphere, radius: 0.17218064029848698}
    pose: {position: [50.73709123292517, -1.1443912349492464, 9.313365937606052], orientation_wxyz: [0.4405559780453104, -0.8453691011890827, -0.2544317113552828, 0.1628680976131434]}
    motion: {type: static}
  - id: "static_740"
    shape: {type: sphere, radius: 0.8231048555627388}
    pose: {position: [50.87215553108952, -7.061514545298526, 9.421172854733014], orientation_wxyz: [0.6711011907648605, 0.22049027948628375, -0.6735571164088004, 0.21755008467272133]}
    motion: {type: static}
  - id: "static_741"
    shape: {type: sphere, radius: 0.6004549974429113}
    pose: {position: [50.07302817658059, 3.8332904293479046, 0.9599058551688155], orientation_wxyz: [0.08196600585325148, -0.9780316634758525, -0.08262780150309132, -0.17294012126134123]}
    motion: {type: static}
  - id: "static_742"
    shape: {type: sphere, radius: 0.6064643129818146}
    pose: {position: [55.895086456528155, 9.334909018545904, 2.7231336739026912], orientation_wxyz: [-0.31994778626445713, 0.5875245857331194, 0.3775614352833925, 0.6402309253779799]}
    motion: {type: static}
  - id: "static_743"
    shape: {type: sphere, radius: 0.4007025395991045}
    pose: {position: [21.53222946239272, 5.801028314403588, 8.588952773257006], orientation_wxyz: [0.7277302298523053, -0.04427388711363113, -0.04071613589731345, 0.6832208513771751]}
    motion: {type: static}
  - id: "static_744"
    shape: {type: sphere, radius: 0.6541957548147014}
    pose: {position: [53.8300630625738, -6.736661917836091, 4.901115889787904], orientation_wxyz: [0.47142277721991144, -0.5484927991132219, 0.500593458592257, 0.47573354270416]}
    motion: {type: static}
  - id: "static_745"
    shape: {type: sphere, radius: 0.05903073378171403}
    pose: {position: [54.662970168210606, 7.862542553073801, 8.190043736350985], orientation_wxyz: [0.5139971295660725, -0.31038300455557244, 0.09100243529295693, -0.7944733463443848]}
    motion: {type: static}
  - id: "static_746"
    shape: {type: sphere, radius: 1.2834315285184341}
    pose: {position: [45.86233254443749, -4.935390406897621, 7.729938228534564], orientation_wxyz: [-0.1893689168699343, 0.3444241141094434, -0.7141086172731956, -0.5792756905650345]}
    motion: {type: static}
  - id: "static_747"
    shape: {type: sphere, radius: 0.5442025563542768}
    pose: {position: [55.6524572940808, -9.00727237743072, 9.116008281928648], orientation_wxyz: [0.3195430166304091, 0.3171727864906897, -0.5635592548807088, 0.6925999207845535]}
    motion: {type: static}
  - id: "static_748"
    shape: {type: sphere, radius: 0.3641139131188128}
    pose: {position: [59.49018525667689, 6.09762296104098, 3.641370454374311], orientation_wxyz: [-0.3217576360995955, 0.566987752786552, 0.47142800767037696, 0.5939297478537298]}
    motion: {type: static}
  - id: "static_749"
    shape: {type: sphere, radius: 0.963470182576007}
    pose: {position: [57.03411488129856, -5.489538297750583, 0.8764905816501545], orientation_wxyz: [0.06241961486098589, -0.9374571392707925, -0.2505710108527179, -0.23343537056554903]}
    motion: {type: static}
  - id: "static_750"
    shape: {type: sphere, radius: 0.327355712544472}
    pose: {position: [51.626987646827416, 6.782287203660879, 3.253776898871884], orientation_wxyz: [0.1036150445338068, -0.9481523615520198, 0.1393485212364518, 0.26618228990449266]}
    motion: {type: static}
  - id: "static_751"
    shape: {type: sphere, radius: 0.1160289350541178}
    pose: {position: [57.605000446101755, -9.711422177331382, 1.9880165631758784], orientation_wxyz: [0.00043061822098972025, -0.6491914276252401, 0.18500245493488618, -0.7377834347109697]}
    motion: {type: static}
  - id: "static_752"
    shape: {type: sphere, radius: 1.0234103803016745}
    pose: {position: [57.060852382514994, 0.5497843823760888, 3.6923505005609747], orientation_wxyz: [0.7914204078347425, 0.10982202355545237, -0.18389313005833635, 0.5725174040343431]}
    motion: {type: static}
  - id: "static_753"
    shape: {type: sphere, radius: 0.7052638874801441}
    pose: {position: [59.37193002350115, 9.398014030415094, 3.262619653772534], orientation_wxyz: [0.6102703907592592, 0.5202196319991572, -0.5071754666437079, 0.31577623514118314]}
    motion: {type: static}
  - id: "static_754"
    shape: {type: sphere, radius: 0.6492274075322266}
    pose: {position: [46.829225738931406, 0.4270596269110527, 6.586351543242902], orientation_wxyz: [0.18597203645197236, 0.6799973161022584, -0.47900161187395496, -0.5230444604178351]}
    motion: {type: static}
  - id: "static_755"
    shape: {type: sphere, radius: 0.2988423870501526}
    pose: {position: [52.1758308196886, -9.228943758420202, 7.5770995479714776], orientation_wxyz: [0.23172442947962646, -0.8695144661861719, 0.4361383242551423, -0.005634180617844667]}
    motion: {type: static}
  - id: "static_756"
    shape: {type: sphere, radius: 0.11871643616400912}
    pose: {position: [45.734261648208204, 5.040196322419382, 5.090851685220564], orientation_wxyz: [0.3966659158652401, 0.08257186685821932, 0.46936310550732496, -0.7845612233489867]}
    motion: {type: static}
  - id: "static_757"
    shape: {type: sphere, radius: 1.2965037534773014}
    pose: {position: [58.39118220763939, -0.6179556189545803, 4.902668815097896], orientation_wxyz: [0.7160901524708477, -0.10479744364087029, -0.5708969873703322, 0.3876970713741535]}
    motion: {type: static}
  - id: "static_758"
    shape: {type: sphere, radius: 0.13315519911909912}
    pose: {position: [50.955326627455136, 7.70224323598114, 8.71191929909067], orientation_wxyz: [0.23879984101050422, 0.8332504628952336, 0.07579943044552404, 0.4928719391103242]}
    motion: {type: static}
  - id: "static_759"
    shape: {type: sphere, radius: 1.1231387403652815}
    pose: {position: [56.91742654437518, 9.841895781813651, 0.32598558425390833], orientation_wxyz: [0.30018836929509557, 0.7792013246787208, -0.3523111991400808, -0.4226216481906202]}
    motion: {type: static}
  - id: "static_760"
    shape: {type: sphere, radius: 1.3196830185467585}
    pose: {position: [50.705875377234044, 5.168224603718487, 7.390251482224931], orientation_wxyz: [-0.24641380012137298, 0.6887401616998216, 0.3822276540298604, 0.5646408143822732]}
    motion: {type: static}
  - id: "static_761"
    shape: {type: sphere, radius: 1.184144967981819}
    pose: {position: [45.834639826840885, -0.28225462785200506, 5.2463430152810355], orientation_wxyz: [-0.06505864021174143, 0.9000695090220164, -0.4057090008978531, -0.1450601904491065]}
    motion: {type: static}
  - id: "static_762"
    shape: {type: sphere, radius: 1.203029206199911}
    pose: {position: [47.03954024917826, -5.321836367493848, 2.058033035398874], orientation_wxyz: [0.7067431727027655, 0.07921845905319777, 0.513803771503541, -0.47983768919500563]}
    motion: {type: static}
  - id: "static_763"
    shape: {type: sphere, radius: 0.7208373277564993}
    pose: {position: [43.67999078184729, -1.8463045761797545, 7.843610054915785], orientation_wxyz: [0.8328714717603118, 0.20700969824904145, 0.22513397860492113, -0.46128818328261084]}
    motion: {type: static}
  - id: "static_764"
    shape: {type: sphere, radius: 0.6604723790039233}
    pose: {position: [45.10197492557295, 5.536411524265574, 9.900717392869085], orientation_wxyz: [-0.1373953336582449, 0.8063850456661235, 0.4018286236723059, 0.4115816293429579]}
    motion: {type: static}
  - id: "static_765"
    shape: {type: sphere, radius: 0.7701343707286389}
    pose: {position: [58.26836216574436, -9.4015738839468, 0.854065044087956], orientation_wxyz: [-0.41246677028530965, -0.507411168564546, 0.49905125507562553, -0.568641287837781]}
    motion: {type: static}
  - id: "static_766"
    shape: {type: sphere, radius: 1.3966085364595804}
    pose: {position: [43.039624933904996, 2.659587247841614, 7.941639608872093], orientation_wxyz: [0.575738054013388, 0.022799983707498292, -0.1973391890216204, 0.7931349811854878]}
    motion: {type: static}
  - id: "static_767"
    shape: {type: sphere, radius: 1.2534606093142795}
    pose: {position: [58.36857813237742, 9.534215229354654, 0.5169251933755226], orientation_wxyz: [0.36841105439928123, 0.3537743804032412, -0.7905994346377704, -0.3377417900070267]}
    motion: {type: static}
  - id: "static_768"
    shape: {type: sphere, radius: 1.4678412729720305}
    pose: {position: [47.4191344624578, -3.184027377475312, 9.367342113139506], orientation_wxyz: [0.6496486912272575, 0.44015364039382265, -0.3954774889013922, 0.4773037885948799]}
    motion: {type: static}
  - id: "static_769"
    shape: {type: sphere, radius: 0.18329395765677925}
    pose: {position: [54.07746556284012, -3.0632278292204873, 2.5699920864460313], orientation_wxyz: [0.6868232104007834, -0.18811659740656075, -0.5777421019593674, 0.39887352263406894]}
    motion: {type: static}
  - id: "static_770"
    shape: {type: sphere, radius: 0.8823126354126056}
    pose: {position: [58.46077380150424, 7.831184106370323, 3.683828314595364], orientation_wxyz: [0.6828270493050963, 0.06485230794688085, 0.7247833599799469, 0.06504214008961351]}
    motion: {type: static}
  - id: "static_771"
    shape: {type: sphere, radius: 1.4074181542493067}
    pose: {position: [43.99820118922084, 1.8189145765425323, 8.22470116644155], orientation_wxyz: [0.6702013490762413, -0.1770392284362389, 0.7146566846552204, 0.09355793054945294]}
    motion: {type: static}
  - id: "static_772"
    shape: {type: sphere, radius: 0.20559612696842766}
    pose: {position: [41.935830686601136, -2.942656995045116, 4.948789937043404], orientation_wxyz: [0.6194622486671, -0.7751109417912757, 0.041748073711228975, -0.11716078154887527]}
    motion: {type: static}
  - id: "static_773"
    shape: {type: sphere, radius: 1.3845416780009703}
    pose: {position: [42.215796160908766, -5.110360838488037, 1.7205073998482734], orientation_wxyz: [0.2113517538261639, -0.12079145156283566, -0.9419097998833327, 0.23139963324881924]}
    motion: {type: static}
  - id: "static_774"
    shape: {type: sphere, radius: 1.2040741600853266}
    pose: {position: [45.77485560176819, 2.6683368259503872, 7.417199392627038], orientation_wxyz: [0.23081156326353885, -0.45866915919961676, -0.4719221897769128, 0.7166854759649601]}
    motion: {type: static}
  - id: "static_775"
    shape: {type: sphere, radius: 1.4910059387364607}
    pose: {position: [48.388707952893256, -1.9784741896464109, 4.652986331337081], orientation_wxyz: [0.2514114581594965, -0.7487754634415671, 0.2788843216162925, -0.5462152681961598]}
    motion: {type: static}
  - id: "static_776"
    shape: {type: sphere, radius: 0.3670489501992923}
    pose: {position: [42.9533418922103, -8.483308354168038, 2.567016735238573], orientation_wxyz: [-0.023532187961547324, 0.5869537593242399, -0.13280916122365338, -0.7983064870336168]}
    motion: {type: static}
  - id: "static_777"
    shape: {type: sphere, radius: 0.98938924660774}
    pose: {position: [40.24421385306189, 4.264906085052264, 7.030873594213808], orientation_wxyz: [-0.1529335483868351, -0.5745142399686397, 0.7355503706049331, -0.324823598517739]}
    motion: {type: static}
  - id: "static_778"
    shape: {type: sphere, radius: 1.0448788032542158}
    pose: {position: [50.43132348625357, -4.257259886001526, 5.424241925745239], orientation_wxyz: [0.007278805683639922, -0.4735567866336977, -0.7043810479961514, 0.5287138432506093]}
    motion: {type: static}
  - id: "static_779"
    shape: {type: sphere, radius: 0.9958889275626984}
    pose: {position: [47.33546367967627, -5.289335264007029, 5.118007087116402], orientation_wxyz: [0.6399046661046589, 0.3540210404819527, 0.05188842153956494, -0.6800725791440888]}
    motion: {type: static}
  - id: "static_780"
    shape: {type: sphere, radius: 1.3699307018606381}
    pose: {position: [52.8953776744778, 1.7347657258609068, 4.549190087857672], orientation_wxyz: [0.30672919110892843, -0.0213006460689856, 0.19484002042457504, -0.9313972580159647]}
    motion: {type: static}
  - id: "static_781"
    shape: {type: sphere, radius: 0.20624810718022057}
    pose: {position: [56.20613466556389, -8.09442530666366, 8.887675085356099], orientation_wxyz: [0.6081804850630377, -0.7637760052371223, -0.2015139921545142, -0.07845267604398241]}
    motion: {type: static}
  - id: "static_782"
    shape: {type: sphere, radius: 0.2308464984605182}
    pose: {position: [43.923069098018786, -1.2622215914757042, 5.029787132881963], orientation_wxyz: [0.8762819055391681, -0.07815919437942194, 0.4608132030106525, -0.1169288428475501]}
    motion: {type: static}
  - id: "static_783"
    shape: {type: sphere, radius: 0.8075301945151412}
    pose: {position: [49.26334945692881, 4.757903637887166, 8.62707858476947], orientation_wxyz: [-0.10714921015048612, -0.43730866841289084, 0.7181881178619137, -0.530552544671151]}
    motion: {type: static}
  - id: "static_784"
    shape: {type: sphere, radius: 0.15299372601586222}
    pose: {position: [58.61172620789094, -3.694474960247276, 5.176370923537915], orientation_wxyz: [0.6965450380622469, -0.5191637369159506, -0.1987361450485741, -0.4536496102429284]}
    motion: {type: static}
  - id: "static_785"
    shape: {type: sphere, radius: 0.9005654954334399}
    pose: {position: [40.4164501640779, -4.135900182607626, 2.550055009904363], orientation_wxyz: [0.24732039271403833, -0.5335569923076028, 0.40885651259487554, -0.697843758599441]}
    motion: {type: static}
  - id: "static_786"
    shape: {type: sphere, radius: 0.5798948116389313}
    pose: {position: [40.61176759642678, 8.604818808379378, 1.9244126282912954], orientation_wxyz: [0.5882315747055364, 0.37124026902895635, -0.7152849102595302, 0.06731845457056312]}
    motion: {type: static}
  - id: "static_787"
    shape: {type: sphere, radius: 0.953346860566841}
    pose: {position: [58.90802439798277, -1.4231863292120117, 5.217567383966195], orientation_wxyz: [0.12976008848924067, -0.29687780796042473, 0.8663277700579455, -0.3801342939045429]}
    motion: {type: static}
  - id: "static_788"
    shape: {type: sphere, radius: 0.06102037001492115}
    pose: {position: [57.919466309208644, -2.2250518170084854, 7.024236518846534], orientation_wxyz: [0.4806038147411688, 0.6241375489077061, -0.4778322331396617, 0.38877840767264943]}
    motion: {type: static}
  - id: "static_789"
    shape: {type: sphere, radius: 0.7904282624802447}
    pose: {position: [49.36894383611807, 2.8907733426128353, 9.279337852046357], orientation_wxyz: [0.10896670457670236, -0.3086722811442265, -0.5976225647720288, 0.7319118459365276]}
    motion: {type: static}
  - id: "static_790"
    shape: {type: sphere, radius: 0.39304599271102947}
    pose: {position: [51.89183854414022, 2.877412475795131, 2.484508114034395], orientation_wxyz: [6.24044370135246e-05, -0.8281408782809849, -0.4177693199848447, 0.37369971515253464]}
    motion: {type: static}
  - id: "static_791"
    shape: {type: sphere, radius: 1.1390457088912462}
    pose: {position: [42.06010228950626, -1.0576033230143, 4.95690051643253], orientation_wxyz: [-0.005602820725052436, -0.08700359547022084, -0.6170930844499578, 0.7820454640871042]}
    motion: {type: static}
  - id: "static_792"
    shape: {type: sphere, radius: 0.9735213814353336}
    pose: {position: [42.52965838780048, -1.9654176940216281, 0.8968157791958498], orientation_wxyz: [0.1354014120799365, 0.7227106831249195, -0.13184291821469274, -0.664810627938893]}
    motion: {type: static}
  - id: "static_793"
    shape: {type: sphere, radius: 0.23320848682079587}
    pose: {position: [57.472036830968094, -0.1116460481392938, 8.203148056306558], orientation_wxyz: [0.11607069574257382, 0.00942619276652882, 0.8748110624056097, -0.4702598702552997]}
    motion: {type: static}
  - id: "static_794"
    shape: {type: sphere, radius: 0.6546322976734191}
    pose: {position: [41.63044772464627, -0.37402934721991343, 4.5519098546294785], orientation_wxyz: [0.47446112333168533, -0.6184298877292135, 0.10237910369843412, -0.6180207403768686]}
    motion: {type: static}
  - id: "static_795"
    shape: {type: sphere, radius: 1.3735383236507623}
    pose: {position: [41.61722139374333, -7.323376663961943, 7.190542298119615], orientation_wxyz: [0.6435443204608107, -0.18952759447628453, 0.3833238106979773, 0.6348171820978441]}
    motion: {type: static}
  - id: "static_796"
    shape: {type: sphere, radius: 0.8839351870118517}
    pose: {position: [40.31036126134294, 4.69828191234696, 3.472990477785781], orientation_wxyz: [0.8518425400066653, 0.22992589641873803, 0.35513061229402937, -0.30883752589784214]}
    motion: {type: static}
  - id: "static_797"
    shape: {type: sphere, radius: 0.9751888322580241}
    pose: {position: [53.563958130688036, -2.5905567962721987, 2.6765580815619616], orientation_wxyz: [0.17739366830369604, -0.0384954973341423, -0.9213516932166969, 0.3437450225639363]}
    motion: {type: static}
  - id: "static_798"
    shape: {type: sphere, radius: 0.9672654201089075}
    pose: {position: [43.24286686315203, -2.674219850998753, 0.7971133738368286], orientation_wxyz: [0.2112736283123235, 0.4619181993029698, -0.8557565929847425, -0.09836505830625938]}
    motion: {type: static}
  - id: "static_799"
    shape: {type: sphere, radius: 0.7823905232161185}
    pose: {position: [59.17417029806127, 8.24313467777418, 0.7279498644902282], orientation_wxyz: [0.6745094700854816, -0.1848009290866691, -0.6892854151206819, -0.18913277842726334]}
    motion: {type: static}
  - id: "static_800"
    shape: {type: sphere, radius: 0.7255042610848929}
    pose: {position: [48.62041019805708, 8.50131923011805, 1.830649286667223], orientation_wxyz: [0.639014872781406, -0.2323452770417695, 0.7085735392984441, 0.18867751325111154]}
    motion: {type: static}
  - id: "static_801"
    shape: {type: sphere, radius: 0.7531309211737054}
    pose: {position: [51.7984606280503, 6.844434618821392, 5.578234788886761], orientation_wxyz: [0.6894084732524335, 0.33338046746697014, -0.6371103226690246, 0.08754346159379656]}
    motion: {type: static}
  - id: "static_802"
    shape: {type: sphere, radius: 1.3100145367265148}
    pose: {position: [56.00995943135072, 1.6309669026691775, 5.171236132341529], orientation_wxyz: [0.1528317346744979, -0.5502863519097427, 0.15962740791866956, 0.805199653762604]}
    motion: {type: static}
  - id: "static_803"
    shape: {type: sphere, radius: 0.9483919377943351}
    pose: {position: [45.382254334809325, -0.6157248526384649, 0.40851049957601027], orientation_wxyz: [-0.3187127210683807, 0.5301290712070197, -0.5728390395195844, -0.5378111230651996]}
    motion: {type: static}
  - id: "static_804"
    shape: {type: sphere, radius: 1.4073654989388011}
    pose: {position: [58.22495373316831, 2.8504152040915507, 3.9520245280905977], orientation_wxyz: [0.07667304352042575, -0.48247563422353057, 0.4407076415955049, -0.75307056868347]}
    motion: {type: static}
  - id: "static_805"
    shape: {type: sphere, radius: 0.9151137540313173}
    pose: {position: [51.283075078442224, 1.5250205106047776, 0.22191681558811904], orientation_wxyz: [0.356903383398031, 0.4098175662158126, -0.42235186146980624, 0.7254574022318442]}
    motion: {type: static}
  - id: "static_806"
    shape: {type: sphere, radius: 1.247132762282285}
    pose: {position: [50.75098776210986, 5.410829725598216, 2.7062785268216096], orientation_wxyz: [-0.2371290830757941, -0.6070352483920955, 0.5266185949163851, -0.5458487525473261]}
    motion: {type: static}
  - id: "static_807"
    shape: {type: sphere, radius: 0.4734676905197081}
    pose: {position: [46.34196817315715, 0.5761834805632837, 9.637656205437109], orientation_wxyz: [-0.21542102388391282, -0.5202249575291955, -0.6014873503525004, 0.5667210454875322]}
    motion: {type: static}
  - id: "static_808"
    shape: {type: sphere, radius: 0.18395167207476731}
    pose: {position: [59.95572808301505, -6.009528210960939, 9.495404609216445], orientation_wxyz: [0.08704852320591111, 0.6285792889115309, -0.029687503299746176, -0.7722883427237341]}
    motion: {type: static}
  - id: "static_809"
    shape: {type: sphere, radius: 0.6868449656613804}
    pose: {position: [41.85513779446183, -4.764977287292944, 8.477381973893626], orientation_wxyz: [0.8217672271944211, 0.3291070577885178, 0.3633962579881854, -0.2903968465792322]}
    motion: {type: static}
  - id: "static_810"
    shape: {type: sphere, radius: 1.4372703254145902}
    pose: {position: [50.23111158469297, -1.5466229191448395, 0.4114448652371161], orientation_wxyz: [0.6336299450490503, 0.6429573673868908, 0.38369066961254095, -0.194680216027043]}
    motion: {type: static}
  - id: "static_811"
    shape: {type: sphere, radius: 0.18285088483469758}
    pose: {position: [47.206196063483596, 5.01598399187049, 9.318279829548949], orientation_wxyz: [0.6257681438683027, -0.4285536558372623, -0.5824404437776243, -0.2924365292508118]}
    motion: {type: static}
  - id: "static_812"
    shape: {type: sphere, radius: 0.3031161602245012}
    pose: {position: [52.381540872133385, 5.551658630682175, 1.8398515793749592], orientation_wxyz: [0.5975219124701847, -0.17171701148967627, 0.7818788849788275, 0.046327543721773834]}
    motion: {type: static}
  - id: "static_813"
    shape: {type: sphere, radius: 0.31780601630763256}
    pose: {position: [44.147345307539965, 5.368855152923306, 6.991481366750366], orientation_wxyz: [0.3903682369049897, 0.8235191644649855, 0.12411945111593378, 0.3924578795606749]}
    motion: {type: static}
  - id: "static_814"
    shape: {type: sphere, radius: 1.0593300506915608}
    pose: {position: [45.07765130246929, 5.748263831965179, 4.921373483743874], orientation_wxyz: [0.6524037775089062, 0.15964953076957425, -0.7085937980444236, 0.2162779872990839]}
    motion: {type: static}
  - id: "static_815"
    shape: {type: sphere, radius: 0.5741956472870807}
    pose: {position: [43.99330485128643, 7.0292744094973045, 5.88973216113962], orientation_wxyz: [-0.17545758646466092, -0.747629540312166, 0.5921970151981084, -0.24406433781908174]}
    motion: {type: static}
  - id: "static_816"
    shape: {type: sphere, radius: 0.8443712346186922}
    pose: {position: [59.201229373491785, -3.216351736282168, 3.0588876014966226], orientation_wxyz: [-0.3647419131862475, 0.5323821662656791, -0.4952110739013974, -0.5816343852394936]}
    motion: {type: static}
  - id: "static_817"
    shape: {type: sphere, radius: 0.8751324061432031}
    pose: {position: [48.287644357723124, -2.4412893269888025, 9.71231689266031], orientation_wxyz: [0.6664512178485198, -0.13458032662021702, 0.586113670560038, 0.44068319130375244]}
    motion: {type: static}
  - id: "static_818"
    shape: {type: sphere, radius: 0.8080845466118809}
    pose: {position: [48.87161567792157, 7.043052106032906, 4.127917200167877], orientation_wxyz: [0.3339146196641648, -0.27716378079128146, 0.4929295586995783, 0.7541231434933274]}
    motion: {type: static}
  - id: "static_819"
    shape: {type: sphere, radius: 0.3924215405403233}
    pose: {position: [43.93769718708, -9.268872101559465, 4.553366601498039], orientation_wxyz: [0.772170996789027, -0.16236111579277546, 0.6140739388875887, -0.017436094042170808]}
    motion: {type: static}
  - id: "static_820"
    shape: {type: sphere, radius: 1.391975297204216}
    pose: {position: [42.86321088502339, 7.138956361964855, 1.6324356495538028], orientation_wxyz: [0.5367746724588437, -0.5962612011964974, 0.33902601875169047, 0.49133175102347043]}
    motion: {type: static}
  - id: "static_821"
    shape: {type: sphere, radius: 0.23419897053899302}
    pose: {position: [59.02496641777289, 0.8211275102808209, 5.643134499499594], orientation_wxyz: [0.6626312159432484, 0.5136205794131761, 0.5394975439185281, 0.0778214120067309]}
    motion: {type: static}
  - id: "static_822"
    shape: {type: sphere, radius: 1.044014161956075}
    pose: {position: [40.210907300733936, -6.125924586976237, 1.0588746091988799], orientation_wxyz: [0.1967252392945896, 0.6986695437224119, -0.36758438041177033, -0.5814135982039792]}
    motion: {type: static}
  - id: "static_823"
    shape: {type: sphere, radius: 0.11134743042814726}
    pose: {position: [50.23792206380179, -8.73206634723311, 5.906899203968421], orientation_wxyz: [-0.09076600017436517, 0.882295835990803, -0.40248104911610016, -0.2265493237863239]}
    motion: {type: static}
  - id: "static_824"
    shape: {type: sphere, radius: 0.09321619597845601}
    pose: {position: [55.00199543887451, -2.7973134924448084, 8.373423600520754], orientation_wxyz: [0.777471666760605, -0.11962847476871061, -0.2163449485531569, 0.5782920530705317]}
    motion: {type: static}
  - id: "static_825"
    shape: {type: sphere, radius: 0.2387394504250846}
    pose: {position: [56.019805961674784, -3.271415441728392, 5.9090804122501615], orientation_wxyz: [0.7054710081163619, 0.08035538493150968, -0.6997404195389073, 0.07884804425797114]}
    motion: {type: static}
  - id: "static_826"
    shape: {type: sphere, radius: 0.39144095750673474}
    pose: {position: [46.2339907110745, -3.425140669665745, 9.546304567892937], orientation_wxyz: [0.45143815348932803, 0.5968621381725427, -0.1529214354668836, 0.6454256085444662]}
    motion: {type: static}
  - id: "static_827"
    shape: {type: sphere, radius: 1.0301208111921172}
    pose: {position: [52.80912024952791, 8.494985487465495, 7.3916474535848895], orientation_wxyz: [0.22318007478450225, 0.455965299718127, 0.1971339209500627, -0.8387040699096415]}
    motion: {type: static}
  - id: "static_828"
    shape: {type: sphere, radius: 0.654072360887106}
    pose: {position: [59.93889099677928, 8.763260005621355, 6.632996258568284], orientation_wxyz: [0.8171429622499443, -0.3975108397137884, -0.24991093300333256, -0.3343755928904336]}
    motion: {type: static}
  - id: "static_829"
    shape: {type: sphere, radius: 1.4399139782501054}
    pose: {position: [52.00424350250171, 5.906928268513997, 1.350435063500851], orientation_wxyz: [0.09128627690680463, 0.20239013794248606, 0.35027143813976247, 0.9099532775563909]}
    motion: {type: static}
  - id: "static_830"
    shape: {type: sphere, radius: 0.4223772011855406}
    pose: {position: [54.7384767307356, 1.2773589916205559, 6.766204045577079], orientation_wxyz: [0.29729341285144184, -0.23585054553029788, -0.8894059114455439, 0.25484950761954445]}
    motion: {type: static}
  - id: "static_831"
    shape: {type: sphere, radius: 0.062382213591082675}
    pose: {position: [43.777655831670295, 0.2911750208427897, 2.207960137796099], orientation_wxyz: [-0.3584962313825316, 0.5404034731378183, -0.5821589857713867, -0.4904441391134532]}
    motion: {type: static}
  - id: "static_832"
    shape: {type: sphere, radius: 0.06647422224650326}
    pose: {position: [46.49606904495654, 3.826217494335296, 9.475393487743775], orientation_wxyz: [0.94229459667901, -0.2088542611968539, -0.25707656369582443, 0.048707607699462994]}
    motion: {type: static}
  - id: "static_833"
    shape: {type: sphere, radius: 0.4129022223827519}
    pose: {position: [55.46948006379414, 0.9386169693051176, 8.831699685893291], orientation_wxyz: [0.2467189001757058, 0.187584089149897, 0.7413072257611606, -0.5953197383156259]}
    motion: {type: static}
  - id: "static_834"
    shape: {type: sphere, radius: 0.4100909447089461}
    pose: {position: [59.55298030532663, -4.450982598706219, 0.14538946059096336], orientation_wxyz: [0.04328462481260262, -0.9707685625369736, -0.15179003935281685, -0.18081654569756705]}
    motion: {type: static}
  - id: "static_835"
    shape: {type: sphere, radius: 0.6597990395498515}
    pose: {position: [54.73596103379918, -3.021860938141807, 4.450584424383837], orientation_wxyz: [0.8837569860773995, -0.23135713518352774, 0.3387186582542421, -0.22520465383625565]}
    motion: {type: static}
  - id: "static_836"
    shape: {type: sphere, radius: 0.15712907525415987}
    pose: {position: [47.99364257338594, -1.3169887955989434, 1.2599697379961328], orientation_wxyz: [0.17369431196151564, -0.0363595111506337, 0.38409551953825627, 0.9060788618060459]}
    motion: {type: static}
  - id: "static_837"
    shape: {type: sphere, radius: 1.1723869811686984}
    pose: {position: [49.073637643716204, -4.302461638508199, 5.778655418127848], orientation_wxyz: [0.23647690576536698, -0.19231996794331188, -0.7722737449403583, 0.5573912143600002]}
    motion: {type: static}
  - id: "static_838"
    shape: {type: sphere, radius: 0.4408109650633374}
    pose: {position: [59.07740732123232, -1.8367119872889397, 2.119171537603164], orientation_wxyz: [0.7233777873378712, 0.06194117213956937, -0.40942547508579463, 0.5525021704309524]}
    motion: {type: static}
  - id: "static_839"
    shape: {type: sphere, radius: 0.4341891456454231}
    pose: {position: [52.92120963718421, -0.9389362316477197, 1.366697482190088], orientation_wxyz: [0.1878275256818331, 0.2990435880458388, -0.7430279464689274, -0.568509651466956]}
    motion: {type: static}
  - id: "static_840"
    shape: {type: sphere, radius: 1.314339704708325}
    pose: {position: [47.361426671736986, 3.2097145217003042, 4.407200585240191], orientation_wxyz: [0.5825731763019395, 0.384371888533383, -0.6461236840880856, 0.3088542219546135]}
    motion: {type: static}
  - id: "static_841"
    shape: {type: sphere, radius: 0.5016610363424413}
    pose: {position: [45.04363671495141, 0.9321882981522212, 6.9077781613374665], orientation_wxyz: [0.2513618775720033, 0.39083695321981776, -0.8163735491781915, -0.34292551772000013]}
    motion: {type: static}
  - id: "static_842"
    shape: {type: sphere, radius: 1.1576238210314158}
    pose: {position: [54.891741311540265, 5.965173768704041, 0.08038692176672413], orientation_wxyz: [0.00023617528269391855, 0.06817476219849193, -0.5446110037823564, -0.835913273360095]}
    motion: {type: static}
  - id: "static_843"
    shape: {type: sphere, radius: 0.30537811739825865}
    pose: {position: [41.683830982782005, -3.480000054851198, 5.167564838769127], orientation_wxyz: [0.6009942427725751, 0.18540663306526442, 0.5050151064774193, -0.5910922455921939]}
    motion: {type: static}
  - id: "static_844"
    shape: {type: sphere, radius: 1.098809909013594}
    pose: {position: [44.57434098374095, 2.192065550398862, 7.840534394010204], orientation_wxyz: [0.37375463486462607, -0.3558668847585433, 0.6023607234076769, 0.6089563138232823]}
    motion: {type: static}
  - id: "static_845"
    shape: {type: sphere, radius: 1.0668258590067072}
    pose: {position: [51.93116949074548, 8.733587264729927, 8.963562370542057], orientation_wxyz: [0.3832042290266361, -0.4996111865771341, 0.7751920424790764, 0.051190608320349607]}
    motion: {type: static}
  - id: "static_846"
    shape: {type: sphere, radius: 1.3610993127488553}
    pose: {position: [48.98505589504384, -7.6136892934235405, 8.55665783437506], orientation_wxyz: [0.4382276490374074, -0.19523770088896844, 0.018138370580654137, 0.8772170582492201]}
    motion: {type: static}
  - id: "static_847"
    shape: {type: sphere, radius: 0.07257286143538082}
    pose: {position: [56.29792017703726, -7.853980196398053, 5.33686369903437], orientation_wxyz: [0.591229897374839, 0.5825199833783105, -0.4555453262191602, 0.3218635319121277]}
    motion: {type: static}
  - id: "static_848"
    shape: {type: sphere, radius: 1.4564704691413854}
    pose: {position: [43.168968502529566, 9.833078372782374, 7.922495786086381], orientation_wxyz: [0.2152322704241091, -0.7513470698785274, 0.6227910867171657, -0.03583172698442563]}
    motion: {type: static}
  - id: "static_849"
    shape: {type: sphere, radius: 1.121420589241413}
    pose: {position: [50.65394195125462, 0.6514589049395862, 8.626628422665078], orientation_wxyz: [0.8302283535109123, 0.34622014082318514, 0.19850413739957307, -0.3891639789988085]}
    motion: {type: static}
  - id: "static_850"
    shape: {type: sphere, radius: 1.0445265045410441}
    pose: {position: [57.91716972457155, -7.080561744320219, 2.026197666410895], orientation_wxyz: [0.7407312775174607, -0.07607348666899848, 0.6635939337912835, 0.07192419738017297]}
    motion: {type: static}
  - id: "static_851"
    shape: {type: sphere, radius: 0.4009218819886186}
    pose: {position: [59.61376488931815, -2.1331347423508706, 5.996371419845804], orientation_wxyz: [-0.016360568094015426, -0.48503439159867323, 0.3616354721889574, -0.7960488402308087]}
    motion: {type: static}
  - id: "static_852"
    shape: {type: sphere, radius: 0.4407955301922238}
    pose: {position: [50.1863452288201, 6.9017974733367495, 5.566369773980998], orientation_wxyz: [0.9209197587187252, -0.3774495730157931, -0.07540688498676384, 0.06125699574932854]}
    motion: {type: static}
  - id: "static_853"
    shape: {type: sphere, radius: 0.3435653787183518}
    pose: {position: [54.152476147051395, -3.495544459220099, 5.273225849788375], orientation_wxyz: [-0.03530459622594326, -0.3732019231603847, -0.6584971723232317, 0.652575960388537]}
    motion: {type: static}
  - id: "static_854"
    shape: {type: sphere, radius: 0.3328978123656655}
    pose: {position: [49.17463203824276, 0.24512863408918406, 6.114768492657259], orientation_wxyz: [0.4801652844433415, 0.06478096693850355, 0.6583621181959869, 0.5760243460674651]}
    motion: {type: static}
  - id: "static_855"
    shape: {type: sphere, radius: 1.0845458658212936}
    pose: {position: [43.12897211331152, -6.8589339980192765, 6.818867244015339], orientation_wxyz: [0.6947492149165289, 0.4412869887618727, 0.450211889965628, -0.3462637377143655]}
    motion: {type: static}
  - id: "static_856"
    shape: {type: sphere, radius: 0.681927549656499}
    pose: {position: [57.73964708702786, -5.284923009998074, 6.0486928258608685], orientation_wxyz: [0.44561663545151664, 0.5593923347433098, 0.4406325334570525, -0.54253939995038]}
    motion: {type: static}
  - id: "static_857"
    shape: {type: sphere, radius: 1.044909575905179}
    pose: {position: [50.83935274819004, 2.4971969673308614, 0.40742623012743673], orientation_wxyz: [-0.37313724084177496, 0.1587055979491776, 0.9038730719361497, 0.13636202735838546]}
    motion: {type: static}
  - id: "static_858"
    shape: {type: sphere, radius: 0.7314297918898682}
    pose: {position: [45.22578980850285, -5.960847981188344, 5.149629168409495], orientation_wxyz: [0.4286224467573319, 0.05704007286925232, 0.8937502200733353, 0.11933051722712576]}
    motion: {type: static}
  - id: "static_859"
    shape: {type: sphere, radius: 0.3700924293151014}
    pose: {position: [41.880873762994334, 6.003537232296814, 3.235318927490601], orientation_wxyz: [0.7859119907511753, 0.1841590502176074, -0.10700057609369486, -0.5804986337038965]}
    motion: {type: static}
  - id: "static_860"
    shape: {type: sphere, radius: 0.5695990002023038}
    pose: {position: [50.237492184871506, 9.371251857054162, 9.627230326584295], orientation_wxyz: [0.8922378990846093, 0.11445090010716025, 0.42006636666669095, -0.11981974168386739]}
    motion: {type: static}
  - id: "static_861"
    shape: {type: sphere, radius: 1.0135582885287844}
    pose: {position: [49.58601449215222, -4.413232848372037, 1.3039508896688545], orientation_wxyz: [-0.15338832574864592, 0.686178330263751, -0.43703855974932915, -0.560917656962865]}
    motion: {type: static}
  - id: "static_862"
    shape: {type: sphere, radius: 0.09953963853964123}
    pose: {position: [47.79725552374153, -3.330954827868071, 7.057705601729748], orientation_wxyz: [0.32973912921380555, 0.04684348042740033, 0.30447996420777645, 0.8923955100754375]}
    motion: {type: static}
  - id: "static_863"
    shape: {type: sphere, radius: 0.18558512461800003}
    pose: {position: [46.37326339356768, -2.6012043634722692, 0.8132319324152582], orientation_wxyz: [-0.2966246856818649, 0.44614268127225, -0.639653932458363, -0.5511926618541781]}
    motion: {type: static}
  - id: "static_864"
    shape: {type: sphere, radius: 0.9467782789809818}
    pose: {position: [49.16682329317294, 7.533752763589739, 5.119830729084105], orientation_wxyz: [0.3083061754768509, 0.669951478693589, 0.010342273889270226, -0.6752816862094735]}
    motion: {type: static}
  - id: "static_865"
    shape: {type: sphere, radius: 1.1128587423730203}
    pose: {position: [45.825011624377254, 1.078982847252357, 7.834792119648246], orientation_wxyz: [0.26939057685695134, 0.2679113755053299, -0.23708948830576965, 0.8941145265067723]}
    motion: {type: static}
  - id: "static_866"
    shape: {type: sphere, radius: 0.7462756413866527}
    pose: {position: [59.71582416902178, -1.1478943962691233, 2.7509418272107866], orientation_wxyz: [0.7311327991200423, 0.28393814219552904, -0.5765114954495727, 0.2290381127060316]}
    motion: {type: static}
  - id: "static_867"
    shape: {type: sphere, radius: 0.19552176146142008}
    pose: {position: [49.7835289629207, -7.6171079298921125, 3.080507118472072], orientation_wxyz: [0.6602453295950681, 0.07987561264286962, 0.20538730766646413, -0.717991674814094]}
    motion: {type: static}
  - id: "static_868"
    shape: {type: sphere, radius: 1.29260644367886}
    pose: {position: [56.903422964329906, 3.8877115895451944, 1.703328330278513], orientation_wxyz: [0.6971675008658713, 0.3950364675746542, -0.5798284744935337, 0.1473180409490842]}
    motion: {type: static}
  - id: "static_869"
    shape: {type: sphere, radius: 1.350050509922692}
    pose: {position: [54.08395487830714, 2.872730621447431, 4.29775131293594], orientation_wxyz: [0.49634817544649446, -0.5326148298256073, 0.41313828436869976, 0.5470618701478495]}
    motion: {type: static}
  - id: "static_870"
    shape: {type: sphere, radius: 0.43659548022676586}
    pose: {position: [57.13508650476538, 9.046173898629338, 6.5499288112847065], orientation_wxyz: [0.5837814385976188, -0.0806558939957063, 0.8072501855900681, -0.03226447857084966]}
    motion: {type: static}
  - id: "static_871"
    shape: {type: sphere, radius: 0.46003196141024044}
    pose: {position: [44.86569032480885, -1.6805364812073549, 2.120901199960125], orientation_wxyz: [-0.3916074381552272, -0.25145747158852466, -0.8718633422618352, 0.1525354607421769]}
    motion: {type: static}
  - id: "static_872"
    shape: {type: sphere, radius: 1.1800776067154042}
    pose: {position: [56.39334220360573, 1.1590228762977475, 7.723977330210191], orientation_wxyz: [0.6585363498702371, -0.049415259510241394, 0.4757631428087404, 0.5809797242347364]}
    motion: {type: static}
  - id: "static_873"
    shape: {type: sphere, radius: 0.28779633597608284}
    pose: {position: [48.60408602608153, 7.413963671637813, 2.214022329716471], orientation_wxyz: [0.46368200873149057, 0.5849599274776338, -0.02515209417768427, 0.6649723679842404]}
    motion: {type: static}
  - id: "static_874"
    shape: {type: sphere, radius: 0.6550732380353137}
    pose: {position: [41.99746618356549, -5.562352356142732, 2.66936816563872], orientation_wxyz: [0.7851952893658222, -0.47638946265994553, -0.16464661457894675, -0.3597400863567794]}
    motion: {type: static}
  - id: "static_875"
    shape: {type: sphere, radius: 0.84208281089431}
    pose: {position: [41.41641279514864, 7.003651134945208, 4.672230060328918], orientation_wxyz: [0.45755121312462066, -0.059261621510914436, 0.6516387130948204, -0.6020813360171628]}
    motion: {type: static}
  - id: "static_876"
    shape: {type: sphere, radius: 1.1374180994558198}
    pose: {position: [52.65039236415483, 5.641401106334424, 7.536045764101256], orientation_wxyz: [0.2941675677146517, 0.4906489250768026, 0.49437793492690657, 0.654461253156542]}
    motion: {type: static}
  - id: "static_877"
    shape: {type: sphere, radius: 1.3813220578875391}
    pose: {position: [59.555301858775934, 0.28548385699467893, 8.92225292603333], orientation_wxyz: [0.7529968332962749, 0.2452377497548209, 0.4607363640900632, -0.4007196251071844]}
    motion: {type: static}
  - id: "static_878"
    shape: {type: sphere, radius: 1.409143780782372}
    pose: {position: [46.88281446344058, -5.317667272651141, 1.2834135762084853], orientation_wxyz: [0.9013374202528968, -0.3314836650782174, -0.2783773639022198, -0.01467916567848003]}
    motion: {type: static}
  - id: "static_879"
    shape: {type: sphere, radius: 1.0250364969587684}
    pose: {position: [50.185721856000356, -9.84249888888522, 9.892365917978708], orientation_wxyz: [0.5037067173520718, 0.3178798309928818, 0.5503211685447165, 0.5851312394616397]}
    motion: {type: static}
  - id: "static_880"
    shape: {type: sphere, radius: 0.8717806518363884}
    pose: {position: [51.37818916517596, -6.368842757790622, 3.392525365030834], orientation_wxyz: [0.021906406710584185, -0.5836703091998569, 0.7978938516895746, -0.14904523118687577]}
    motion: {type: static}
  - id: "static_881"
    shape: {type: sphere, radius: 0.9950252003897564}
    pose: {position: [59.80882974672864, 2.852345548615588, 3.1914366952355366], orientation_wxyz: [-0.3867793464975447, -0.071588507787284, 0.9067064912773017, -0.15218462915592548]}
    motion: {type: static}
  - id: "static_882"
    shape: {type: sphere, radius: 0.5235687814785461}
    pose: {position: [46.686799407935624, -0.8846193376828317, 5.490146464146585], orientation_wxyz: [0.18784080501812978, -0.08017400402841048, 0.8704844354984322, 0.4478222957861398]}
    motion: {type: static}
  - id: "static_883"
    shape: {type: sphere, radius: 0.8591669231970275}
    pose: {position: [40.35254055726876, -3.455953775225229, 1.4381093321168859], orientation_wxyz: [0.5745004913658293, -0.550422258473632, 0.40257868717134204, 0.4526752958055097]}
    motion: {type: static}
  - id: "static_884"
    shape: {type: sphere, radius: 0.8527032165423738}
    pose: {position: [55.05961523856874, -2.1696823971961336, 1.1795273366356618], orientation_wxyz: [-0.27643742480102046, -0.5474326646197256, -0.5292424486547065, 0.5863465344134795]}
    motion: {type: static}
  - id: "static_885"
    shape: {type: sphere, radius: 0.962265553353596}
    pose: {position: [44.78179937471644, -9.649063067714616, 3.608446494074642], orientation_wxyz: [0.12168901855276654, 0.501981787383898, 0.03071256314701576, 0.8557235572096119]}
    motion: {type: static}
  - id: "static_886"
    shape: {type: sphere, radius: 0.30442524176098584}
    pose: {position: [40.58460785731714, 1.3664342902570397, 2.3969412023984935], orientation_wxyz: [-0.07572658940654517, -0.6071297970044982, -0.52460063558593, 0.5919907654591984]}
    motion: {type: static}
  - id: "static_887"
    shape: {type: sphere, radius: 1.0580358010070074}
    pose: {position: [44.8828529644453, -1.8875065903618111, 3.674499572170947], orientation_wxyz: [-0.3968285218368519, -0.18216666478772064, 0.8514505667888589, -0.290472654154962]}
    motion: {type: static}
  - id: "static_888"
    shape: {type: sphere, radius: 0.41504559337449975}
    pose: {position: [56.701299794620006, -4.53317555061634, 9.524933870346718], orientation_wxyz: [0.21551671069129097, 0.7435581954845825, -0.632261097329593, 0.030325931875161305]}
    motion: {type: static}
  - id: "static_889"
    shape: {type: sphere, radius: 0.3685206260472352}
    pose: {position: [49.110018847031284, -0.4617630204593315, 7.306401297269106], orientation_wxyz: [0.4463207803794236, 0.28997082601907165, 0.5503990030385374, 0.6432539300412425]}
    motion: {type: static}
  - id: "static_890"
    shape: {type: sphere, radius: 0.1244346899859946}
    pose: {position: [40.70247461864981, -0.6901233878379198, 7.1650587541415725], orientation_wxyz: [-0.27756596289206603, 0.6772469487893763, 0.4212903038210569, 0.5355447567716836]}
    motion: {type: static}
  - id: "static_891"
    shape: {type: sphere, radius: 1.3571797983272864}
    pose: {position: [42.176130186045825, 1.2969543624943984, 3.614454811554848], orientation_wxyz: [0.5611185004921189, -0.04423469564020355, 0.6303503424508912, -0.5346473285065014]}
    motion: {type: static}
  - id: "static_892"
    shape: {type: sphere, radius: 0.2035456140666937}
    pose: {position: [40.89248847698746, 0.2666602304454315, 9.601131322897409], orientation_wxyz: [0.5971456838331648, -0.5868165161275067, -0.415528504596306, -0.355527032090888]}
    motion: {type: static}
  - id: "static_893"
    shape: {type: sphere, radius: 0.41862324203427387}
    pose: {position: [59.113673748639215, -8.734846874360251, 2.0859212717193234], orientation_wxyz: [0.7369399126587995, -0.3263192658525399, 0.5416332616103573, 0.23889058537587146]}
    motion: {type: static}
  - id: "static_894"
    shape: {type: sphere, radius: 1.4090415023523064}
    pose: {position: [42.13517287585874, -8.949437873319132, 9.295538762222108], orientation_wxyz: [0.9285454048613665, 0.23721264926429586, 0.25849436227416006, -0.12130232814060302]}
    motion: {type: static}
  - id: "static_895"
    shape: {type: sphere, radius: 1.2936375119997208}
    pose: {position: [48.576205242546166, 8.915952488946026, 1.8735027042888563], orientation_wxyz: [-0.1774956006362857, -0.6097424015165396, 0.3472789127357685, -0.690004979921645]}
    motion: {type: static}
  - id: "static_896"
    shape: {type: sphere, radius: 0.738495395718469}
    pose: {position: [40.129095670938035, 1.4050497676985572, 2.243415062942069], orientation_wxyz: [0.6704117404065867, 0.07178828246998076, 0.7228217825629212, 0.15140413296070504]}
    motion: {type: static}
  - id: "static_897"
    shape: {type: sphere, radius: 1.2392184450072006}
    pose: {position: [58.319933395914966, 9.795249179992112, 5.468355660904526], orientation_wxyz: [0.5800946062788184, 0.5470905253678072, 0.49485765683179767, -0.34539557654078634]}
    motion: {type: static}
  - id: "static_898"
    shape: {type: sphere, radius: 0.07203347331993169}
    pose: {position: [57.306384040218504, 9.964986423294484, 3.5693523115736427], orientation_wxyz: [0.339262058674405, 0.6612380824545294, 0.10411512037751558, -0.6609277536649804]}
    motion: {type: static}
  - id: "static_899"
    shape: {type: sphere, radius: 1.2248321977265026}
    pose: {position: [55.086269171957596, 7.035105409559524, 2.233497901475797], orientation_wxyz: [-0.1627146168252963, 0.6788953672603262, -0.18436554969758823, -0.691834068161268]}
    motion: {type: static}
  - id: "static_900"
    shape: {type: sphere, radius: 0.10862990045412309}
    pose: {position: [43.687962376142664, -1.5221547465191776, 1.06975512199323], orientation_wxyz: [0.29401977378709593, -0.18019298223954477, -0.38754192289118805, 0.8549234584309899]}
    motion: {type: static}
  - id: "static_901"
    shape: {type: sphere, radius: 0.9366024157203012}
    pose: {position: [56.48707572961974, -4.8214133230997325, 3.6288536134079505], orientation_wxyz: [0.2801903609048864, 0.014819677203129787, -0.07441063047977452, -0.9569413758925814]}
    motion: {type: static}
  - id: "static_902"
    shape: {type: sphere, radius: 1.2128200096578041}
    pose: {position: [44.62159565845684, -2.906635693155442, 9.943893771493794], orientation_wxyz: [0.6356161482342175, 0.28350719026358107, 0.7067187518836279, -0.12713925793709055]}
    motion: {type: static}
  - id: "static_903"
    shape: {type: sphere, radius: 0.09078398712203163}
    pose: {position: [43.063039739484864, 8.090708964602513, 0.30675348610690767], orientation_wxyz: [-0.42706138458962883, 0.3407781997574799, 0.7246892467892719, 0.41989794944776504]}
    motion: {type: static}
  - id: "static_904"
    shape: {type: sphere, radius: 1.2056031618672243}
    pose: {position: [58.275687907227166, -0.754430960986916, 3.723450143175111], orientation_wxyz: [0.5107045981964027, 0.48681430962480804, -0.11627537356506484, 0.6990512705287624]}
    motion: {type: static}
  - id: "static_905"
    shape: {type: sphere, radius: 0.5262484318625325}
    pose: {position: [50.014966730002214, -2.361474108827906, 7.81952627816923], orientation_wxyz: [0.651974191910106, -0.2993311103686246, -0.6431735286291456, -0.26769077593257506]}
    motion: {type: static}
  - id: "static_906"
    shape: {type: sphere, radius: 1.3082197633617654}
    pose: {position: [40.537656798124864, 6.249371089136812, 7.012574110008653], orientation_wxyz: [-0.1749326719042834, 0.4628121680846502, 0.8270482887021502, 0.2668231352938849]}
    motion: {type: static}
  - id: "static_907"
    shape: {type: sphere, radius: 0.9228389236742964}
    pose: {position: [51.5125399123953, 0.2804115334382331, 5.112593663092774], orientation_wxyz: [0.9071370468468345, 0.18727916613243728, 0.36081565626327883, 0.10881614938069692]}
    motion: {type: static}
  - id: "static_908"
    shape: {type: sphere, radius: 0.16022727484349558}
    pose: {position: [58.81436299369413, 1.0780840395455797, 5.275106976307682], orientation_wxyz: [-0.2484790081075257, -0.2006207324618045, -0.8870167272688614, 0.33348287779378993]}
    motion: {type: static}
  - id: "static_909"
    shape: {type: sphere, radius: 1.1986762357618352}
    pose: {position: [47.75156959554733, 0.7573773419095886, 9.745587706795272], orientation_wxyz: [0.515836026323111, 0.4467599537145606, 0.536252793887066, 0.4967410580498278]}
    motion: {type: static}
  - id: "static_910"
    shape: {type: sphere, radius: 0.5253976084440255}
    pose: {position: [55.77873984075098, -9.719609998284188, 4.373796576851898], orientation_wxyz: [0.7039168519820128, -0.08541870605822477, -0.6899909616764691, -0.14531752459993597]}
    motion: {type: static}
  - id: "static_911"
    shape: {type: sphere, radius: 0.9195958033612899}
    pose: {position: [43.876653260354296, -4.858179567749794, 1.6148973999232186], orientation_wxyz: [0.09049188823844251, -0.2740290803658647, 0.9380216110374043, -0.19192378305898453]}
    motion: {type: static}
  - id: "static_912"
    shape: {type: sphere, radius: 0.5746087812210221}
    pose: {position: [51.91317401038303, -4.910307585988891, 0.7462879286417334], orientation_wxyz: [0.6817812690855696, -0.13102947505311396, 0.6197689679546738, 0.3659125635336589]}
    motion: {type: static}
  - id: "static_913"
    shape: {type: sphere, radius: 0.5033169496625449}
    pose: {position: [51.25384251606043, -0.0663781331450437, 1.1836597250266179], orientation_wxyz: [0.713080233977613, 0.11500330589644764, 0.627489871335368, 0.2907701513478369]}
    motion: {type: static}
  - id: "static_914"
    shape: {type: sphere, radius: 0.7934951910833821}
    pose: {position: [49.591150532015945, 1.6550364436203786, 2.2341388453221667], orientation_wxyz: [-0.35049551010285157, -0.5751859958795706, -0.4146776910430673, 0.6118466965612865]}
    motion: {type: static}
  - id: "static_915"
    shape: {type: sphere, radius: 1.1562564387800742}
    pose: {position: [43.44011018643529, -8.77660675685732, 8.289890809319498], orientation_wxyz: [0.6494204576580701, 0.049014357692927335, -0.7312237363771108, -0.202885458507578]}
    motion: {type: static}
  - id: "static_916"
    shape: {type: sphere, radius: 0.3379380353198692}
    pose: {position: [58.68842779967788, -5.032752508712164, 2.4836731001883594], orientation_wxyz: [0.8336887332895726, 0.5109453029239578, 0.07433029995006306, 0.19589027519329955]}
    motion: {type: static}
  - id: "static_917"
    shape: {type: sphere, radius: 0.8073547376039505}
    pose: {position: [52.808323081048094, 9.985140219225034, 8.323114984027026], orientation_wxyz: [0.036611388569411776, -0.8782705631089764, 0.3482105534617814, -0.32565293590124555]}
    motion: {type: static}
  - id: "static_918"
    shape: {type: sphere, radius: 0.27945564834703024}
    pose: {position: [57.73519553179628, -9.663883613203176, 4.908335840101518], orientation_wxyz: [-0.07259608243853824, -0.6511076415721351, -0.14740514886938322, 0.740986079483106]}
    motion: {type: static}
  - id: "static_919"
    shape: {type: sphere, radius: 0.05123086604717926}
    pose: {position: [44.230172784798505, 8.553697999487863, 2.6578153748526843], orientation_wxyz: [0.45795145073186067, -0.13755887306889247, 0.876260886210913, -0.059370737821470634]}
    motion: {type: static}
  - id: "static_920"
    shape: {type: sphere, radius: 0.549972159819376}
    pose: {position: [58.30800511993014, -4.153733800780344, 0.3784156521042681], orientation_wxyz: [0.6044639166416057, 0.38206524599684255, 0.686469076348564, -0.13194593020177472]}
    motion: {type: static}
  - id: "static_921"
    shape: {type: sphere, radius: 0.7393201107911629}
    pose: {position: [48.592369273636976, -4.241835292143536, 3.8181691319264432], orientation_wxyz: [0.23007374047869023, 0.455065412219859, -0.20336348609635874, 0.8358378054778632]}
    motion: {type: static}
  - id: "static_922"
    shape: {type: sphere, radius: 0.6219135837076967}
    pose: {position: [59.70456749135694, 9.816286542059885, 7.983031529539088], orientation_wxyz: [0.5087933430310931, 0.5675507478479045, 0.010071174214611955, 0.647235702163028]}
    motion: {type: static}
  - id: "static_923"
    shape: {type: sphere, radius: 0.5475269725183715}
    pose: {position: [56.977781788430995, 0.4700899659119919, 0.6797417404277062], orientation_wxyz: [0.011632206617700314, 0.6968723668500099, 0.2309479229638203, 0.6788936978413967]}
    motion: {type: static}
  - id: "static_924"
    shape: {type: sphere, radius: 1.1234199865965269}
    pose: {position: [40.4368538652952, 4.606385405511958, 6.208955079553932], orientation_wxyz: [0.12044935804400966, 0.8398294280868437, -0.4514371372482647, -0.27637473650679895]}
    motion: {type: static}
  - id: "static_925"
    shape: {type: sphere, radius: 0.474969623130425}
    pose: {position: [51.063891085152484, 1.9598444482978454, 7.541071586989252], orientation_wxyz: [0.9008103092581464, 0.17909536858842542, -0.326562590317244, -0.22320956585619367]}
    motion: {type: static}
  - id: "static_926"
    shape: {type: sphere, radius: 0.6565078659443057}
    pose: {position: [44.35361090587898, -1.0781280579040615, 9.384171971418485], orientation_wxyz: [-0.24211847388835753, -0.36291570204031376, 0.7499705419489691, -0.4972072244279325]}
    motion: {type: static}
  - id: "static_927"
    shape: {type: sphere, radius: 0.7264458869404794}
    pose: {position: [54.35740665726104, -5.424116213316399, 7.472700525508037], orientation_wxyz: [0.33772423960001907, -0.6900631122479863, 0.40181527118992033, 0.4982968261385805]}
    motion: {type: static}
  - id: "static_928"
    shape: {type: sphere, radius: 1.3863029046047282}
    pose: {position: [41.810220277580896, -7.469694098024135, 5.131300713841284], orientation_wxyz: [0.5818081132249476, 0.27010771708685244, -0.5818198853963978, 0.5000267607969376]}
    motion: {type: static}
  - id: "static_929"
    shape: {type: sphere, radius: 1.2603294930328381}
    pose: {position: [50.679563052104776, -9.719006791366416, 2.0130007611589305], orientation_wxyz: [0.16251854274522887, -0.6326693489373165, -0.5986203696705692, 0.4636495133122325]}
    motion: {type: static}
  - id: "static_930"
    shape: {type: sphere, radius: 0.8497443431827778}
    pose: {position: [43.91278685642867, -8.100519224609169, 8.860017085435427], orientation_wxyz: [0.614872627135368, 0.46878173432051096, -0.500583181905991, 0.3893479368893304]}
    motion: {type: static}
  - id: "static_931"
    shape: {type: sphere, radius: 0.664734599562371}
    pose: {position: [56.37330928631111, -7.589177374523626, 3.179184000126943], orientation_wxyz: [0.7079909962479072, -0.44681602379696617, 0.48285418473942393, 0.2568190537903894]}
    motion: {type: static}
  - id: "static_932"
    shape: {type: sphere, radius: 0.8971197983629643}
    pose: {position: [51.254414585247645, 5.431192694901412, 1.808339225919775], orientation_wxyz: [0.36712768918487615, 0.8913723109315493, 0.0499427165973232, 0.2611099159304405]}
    motion: {type: static}
  - id: "static_933"
    shape: {type: sphere, radius: 0.8481594157036817}
    pose: {position: [47.91977850883144, 4.610450310563788, 0.06899434434628815], orientation_wxyz: [-0.1558558406190631, -0.7843826871632349, -0.5510731280810333, 0.23826700260525585]}
    motion: {type: static}
  - id: "static_934"
    shape: {type: sphere, radius: 0.0724247052673321}
    pose: {position: [55.751089095265044, 0.9266815306224618, 3.017819347358958], orientation_wxyz: [0.8975812865829973, -0.4138864612336965, -0.04832562402984916, 0.14391131034628551]}
    motion: {type: static}
  - id: "static_935"
    shape: {type: sphere, radius: 1.1989177380971279}
    pose: {position: [54.74254366599831, -7.562000413180925, 7.4392016095748446], orientation_wxyz: [0.3152731911838056, 0.6191285421321278, 0.09323598952820722, 0.7131547612508953]}
    motion: {type: static}
  - id: "static_936"
    shape: {type: sphere, radius: 0.38067086438455777}
    pose: {position: [54.87241786519225, 5.721917917384241, 4.705837534406324], orientation_wxyz: [0.711878781358236, 0.34416877864242473, 0.49968202126431926, 0.353686768320358]}
    motion: {type: static}
  - id: "static_937"
    shape: {type: sphere, radius: 1.2537544803535217}
    pose: {position: [58.233117665219794, 4.169162095050385, 8.179727554596242], orientation_wxyz: [0.36822100539683106, 0.34500515311900587, -0.5441494833424684, -0.6702880539618791]}
    motion: {type: static}
  - id: "static_938"
    shape: {type: sphere, radius: 1.0697535364261634}
    pose: {position: [56.70318034242956, 6.975366967920124, 3.1310741330315492], orientation_wxyz: [0.4067778969391472, -0.11262585132671345, 0.8993381632020189, -0.11418418622171994]}
    motion: {type: static}
  - id: "static_939"
    shape: {type: sphere, radius: 0.6253775971327297}
    pose: {position: [43.31217885507888, 2.294275789894275, 7.36674838085467], orientation_wxyz: [0.5047177412403947, 0.4937685746755452, -0.4381999985228175, 0.5562673436708985]}
    motion: {type: static}
  - id: "static_940"
    shape: {type: sphere, radius: 0.15833137401910577}
    pose: {position: [59.65488772634511, -7.713839908697546, 9.618426191714445], orientation_wxyz: [0.6857361922204342, 0.2947665782067656, 0.5402804514679307, -0.3885557525155217]}
    motion: {type: static}
  - id: "static_941"
    shape: {type: sphere, radius: 1.194988817110914}
    pose: {position: [59.249168546071346, -3.662393462434821, 3.0581419714978253], orientation_wxyz: [-0.06084888324198426, 0.6465769370062524, -0.14611303055619246, -0.7462483904448313]}
    motion: {type: static}
  - id: "static_942"
    shape: {type: sphere, radius: 1.1786694338419195}
    pose: {position: [40.686341544063744, 8.322479519535676, 5.105938429443607], orientation_wxyz: [-0.21130397498385559, 0.6376659900419274, -0.2761444506690129, -0.6873695932062894]}
    motion: {type: static}
  - id: "static_943"
    shape: {type: sphere, radius: 0.8333943681703606}
    pose: {position: [47.61739515898722, 5.3445283769216605, 6.866600895699037], orientation_wxyz: [0.5351701788956648, 0.7494532610222834, -0.38906584413891754, -0.023247754479067212]}
    motion: {type: static}
  - id: "static_944"
    shape: {type: sphere, radius: 0.1578597298292404}
    pose: {position: [48.554234374369734, -9.111817177319637, 4.660547476115377], orientation_wxyz: [0.3840430708545468, -0.08445693164311596, 0.894660265692389, 0.21203998542082447]}
    motion: {type: static}
  - id: "static_945"
    shape: {type: sphere, radius: 0.6534158336579187}
    pose: {position: [50.71142240427038, 3.8727996735795465, 6.674014575735752], orientation_wxyz: [0.6496879244819322, 0.12446219138190183, -0.1552882957839552, 0.7336895180464887]}
    motion: {type: static}
  - id: "static_946"
    shape: {type: sphere, radius: 0.7629889084535557}
    pose: {position: [47.854762541481904, 6.5706837136025555, 0.8792095905005726], orientation_wxyz: [0.7430605183524994, -0.2920091216205916, -0.3383530689898276, -0.49810534996248584]}
    motion: {type: static}
  - id: "static_947"
    shape: {type: sphere, radius: 0.3636672006968273}
    pose: {position: [52.71190433859999, -4.353043888738355, 1.6320838231517354], orientation_wxyz: [0.11144018201665368, 0.41089104717310776, 0.1451058883814014, -0.8931371195634666]}
    motion: {type: static}
  - id: "static_948"
    shape: {type: sphere, radius: 0.2169244917905404}
    pose: {position: [47.21863781563052, -7.121052466694935, 1.1171353547893659], orientation_wxyz: [0.7153007902345765, -0.15092208930170542, -0.6595847231273386, -0.17468627727337485]}
    motion: {type: static}
  - id: "static_949"
    shape: {type: sphere, radius: 1.0247106006767348}
    pose: {position: [56.24696635588886, 7.720581333535751, 3.434222198929314], orientation_wxyz: [0.815158482832386, 0.19782223014591602, 0.38609464325547377, 0.3838149809164926]}
    motion: {type: static}
  - id: "static_950"
    shape: {type: sphere, radius: 0.9027207068834392}
    pose: {position: [52.104218187861306, -9.45228577239532, 3.2549754328310563], orientation_wxyz: [0.6436026037096574, 0.020569591920447106, 0.7414476722831502, -0.18870063500760742]}
    motion: {type: static}
  - id: "static_951"
    shape: {type: sphere, radius: 1.186074489471176}
    pose: {position: [49.412016738051975, -5.827563307025159, 7.011591597389253], orientation_wxyz: [0.8443717426925278, -0.3437633088680379, -0.29447685685891445, -0.28661215674317814]}
    motion: {type: static}
  - id: "static_952"
    shape: {type: sphere, radius: 0.19364753003713397}
    pose: {position: [57.27203637056268, -7.651929239120559, 3.126140470006138], orientation_wxyz: [0.18793005702744947, 0.8868013116631676, -0.24314024321063352, 0.3451790107025904]}
    motion: {type: static}
  - id: "static_953"
    shape: {type: sphere, radius: 1.0097127539951414}
    pose: {position: [41.11740639920881, 5.818522105483652, 9.290941971492643], orientation_wxyz: [0.9123136020503481, 0.2923432325499319, -0.1936849732882935, 0.21143665013069135]}
    motion: {type: static}
  - id: "static_954"
    shape: {type: sphere, radius: 0.4061706497182511}
    pose: {position: [57.396721308908795, 2.6596819736292794, 9.352438278113114], orientation_wxyz: [0.31327512217031706, 0.48285645448727366, 0.38705621907886384, -0.7203442409442355]}
    motion: {type: static}
  - id: "static_955"
    shape: {type: sphere, radius: 0.708164026116266}
    pose: {position: [42.75343060930236, 4.770867295225026, 6.251421061264029], orientation_wxyz: [0.6835540687826585, 0.2711287979285022, 0.6202465275880578, -0.27301511862802536]}
    motion: {type: static}
  - id: "static_956"
    shape: {type: sphere, radius: 0.62632799709697}
    pose: {position: [50.10350750087914, 5.070282808140567, 4.0824131721511066], orientation_wxyz: [0.6250211482804682, 0.33352251821826095, -0.6223228586720455, 0.33290472153120365]}
    motion: {type: static}
  - id: "static_957"
    shape: {type: sphere, radius: 0.6454670744548864}
    pose: {position: [50.256398612867685, -6.845411331495443, 9.07279569851733], orientation_wxyz: [0.3168481144635717, -0.3476807053483153, 0.151261986592906, 0.869393588026358]}
    motion: {type: static}
  - id: "static_958"
    shape: {type: sphere, radius: 1.166525145498172}
    pose: {position: [48.283866342183394, 8.82134215853511, 4.994792561529813], orientation_wxyz: [0.3565888357376007, -0.6212267651492613, -0.35201894853150517, -0.6024984384745411]}
    motion: {type: static}
  - id: "static_959"
    shape: {type: sphere, radius: 0.2810072992765334}
    pose: {position: [52.02397228504901, 6.907682771779967, 7.248949659390613], orientation_wxyz: [0.15653173842328566, -0.7559125910473907, -0.5436240632747974, 0.329494836667896]}
    motion: {type: static}
  - id: "static_960"
    shape: {type: sphere, radius: 0.10424890200127826}
    pose: {position: [41.14163378103531, -4.658968225779187, 5.246087932299568], orientation_wxyz: [-0.16506905256984244, 0.4807981666155048, 0.8384581880458236, 0.19640060529891]}
    motion: {type: static}
  - id: "static_961"
    shape: {type: sphere, radius: 1.0057784160147225}
    pose: {position: [52.01994793491093, 3.0235149779774257, 8.456965802055965], orientation_wxyz: [0.41387238137117094, -0.8696601966511242, -0.2513408768586659, -0.09606538356141296]}
    motion: {type: static}
  - id: "static_962"
    shape: {type: sphere, radius: 0.21383431541486825}
    pose: {position: [54.595382850947566, 1.8324025097998735, 8.823371607504617], orientation_wxyz: [-0.28654441521628293, -0.2980870356062493, 0.8317450467445713, -0.37045457822479155]}
    motion: {type: static}
  - id: "static_963"
    shape: {type: sphere, radius: 1.25601250850578}
    pose: {position: [45.17968852382036, 4.831910977797536, 9.57790885868945], orientation_wxyz: [0.35188119804496565, 0.558005194897164, -0.3600785046113033, 0.6596615006555294]}
    motion: {type: static}
  - id: "static_964"
    shape: {type: sphere, radius: 0.053994810092421616}
    pose: {position: [52.609799922236434, -1.0784256445995126, 1.2798298222746007], orientation_wxyz: [0.04331104896195792, -0.9405268887274444, -0.09263507598464107, 0.3239630647401151]}
    motion: {type: static}
  - id: "static_965"
    shape: {type: sphere, radius: 0.730496374144193}
    pose: {position: [54.96241240469311, -6.5715450133908, 1.9535375011656486], orientation_wxyz: [0.01342632076409151, -0.9305373005864765, -0.33551978513346425, 0.14610455130476585]}
    motion: {type: static}
  - id: "static_966"
    shape: {type: sphere, radius: 0.35397978775188643}
    pose: {position: [40.68761678854735, -3.374477639345626, 8.593756803547537], orientation_wxyz: [0.6388542544740526, -0.5228820033764844, 0.5243442358828793, 0.20862112640333436]}
    motion: {type: static}
  - id: "static_967"
    shape: {type: sphere, radius: 1.0327484667566538}
    pose: {position: [57.83582415395239, -9.571243008656115, 6.723297719059831], orientation_wxyz: [0.30822995706746115, 0.62282393363532, -0.06177760640818575, 0.7164273644994956]}
    motion: {type: static}
  - id: "static_968"
    shape: {type: sphere, radius: 0.8914824835610287}
    pose: {position: [53.651827655473085, 0.6521840343826248, 9.378730480853456], orientation_wxyz: [-0.37937369848540764, -0.114213301267915, -0.8924167736087454, 0.2159241091049]}
    motion: {type: static}
  - id: "static_969"
    shape: {type: sphere, radius: 0.4148904858460499}
    pose: {position: [55.01639558859175, 4.73704391084453, 3.0436080158544487], orientation_wxyz: [0.3090325894953122, -0.8394784189930568, -0.3496402231787298, 0.27843591185453737]}
    motion: {type: static}
  - id: "static_970"
    shape: {type: sphere, radius: 0.18106055178676922}
    pose: {position: [45.744965673782865, 3.776587856809332, 8.242971305683197], orientation_wxyz: [0.6048180372835277, -0.06680189361457561, -0.6113515294715949, -0.50594659421598]}
    motion: {type: static}
  - id: "static_971"
    shape: {type: sphere, radius: 0.11932099181030889}
    pose: {position: [58.24637067687886, 3.8124479099765214, 7.8690414829690924], orientation_wxyz: [0.3367997610048888, -0.2820171475380461, -0.10685154854335471, 0.8919725309982596]}
    motion: {type: static}
  - id: "static_972"
    shape: {type: sphere, radius: 0.3979144812356809}
    pose: {position: [52.260308556130916, -2.9459987996363513, 5.797415522371332], orientation_wxyz: [0.09190147797665804, -0.7287483188215325, 0.25466674763619856, -0.6289871650589516]}
    motion: {type: static}
  - id: "static_973"
    shape: {type: sphere, radius: 0.7529239573865976}
    pose: {position: [54.83711041441525, -0.04184202959022265, 8.347640373184543], orientation_wxyz: [0.843832432325837, -0.2799941344564621, -0.007995951885092972, -0.45769659773532284]}
    motion: {type: static}
  - id: "static_974"
    shape: {type: sphere, radius: 1.3356152842860212}
    pose: {position: [54.211397917018175, -3.9923948256261355, 1.7109783046346383], orientation_wxyz: [0.23491285544055815, -0.5059522468875491, -0.1578760362214749, 0.8148026947704576]}
    motion: {type: static}
  - id: "static_975"
    shape: {type: sphere, radius: 1.1919823426689742}
    pose: {position: [50.55883603221933, 7.424961509642426, 7.3522524017913575], orientation_wxyz: [0.852042215193624, -0.04408373301781583, -0.49472287656142383, -0.16531776497988995]}
    motion: {type: static}
  - id: "static_976"
    shape: {type: sphere, radius: 0.8704501022125379}
    pose: {position: [53.255397099091994, -1.8692907251331388, 7.349530292287305], orientation_wxyz: [0.31260809897120545, 0.6468551231526505, -0.0965319020857453, 0.6888658926006472]}
    motion: {type: static}
  - id: "static_977"
    shape: {type: sphere, radius: 1.4401614937525002}
    pose: {position: [50.70077554065706, 2.1972579494645004, 5.552841229227736], orientation_wxyz: [-0.06961137080316088, 0.6548841015766884, -0.2934092740045757, -0.692958922653505]}
    motion: {type: static}
  - id: "static_978"
    shape: {type: sphere, radius: 1.1922415774152384}
    pose: {position: [41.33302590616351, -2.051124753805902, 1.1947086991913614], orientation_wxyz: [0.31851936591248325, 0.6704382792236653, 0.3313118619818347, -0.5824863752916887]}
    motion: {type: static}
  - id: "static_979"
    shape: {type: sphere, radius: 0.909788893143205}
    pose: {position: [43.123037728002636, -2.8571439032718615, 1.931046471842769], orientation_wxyz: [0.17670926539431883, -0.7387671898164374, 0.5027367800862729, -0.41261677707409167]}
    motion: {type: static}
  - id: "static_980"
    shape: {type: sphere, radius: 0.66775454568529}
    pose: {position: [44.48259827310092, -5.097509963191209, 2.1658404347240126], orientation_wxyz: [-0.20338891997174427, -0.7539448895813188, -0.40719435674909454, 0.4737011785278053]}
    motion: {type: static}
  - id: "static_981"
    shape: {type: sphere, radius: 1.0659705357665807}
    pose: {position: [46.381475084250525, 5.858125541511878, 8.492742774952546], orientation_wxyz: [-0.33196681753844903, 0.5764822339476774, -0.4942006377329149, -0.5596713282458463]}
    motion: {type: static}
  - id: "static_982"
    shape: {type: sphere, radius: 0.23109748959331905}
    pose: {position: [52.64191646985162, -8.63600649877744, 3.9304818458151103], orientation_wxyz: [0.1248105523947561, -0.8615028347541365, -0.4762905543501734, -0.12402620512741334]}
    motion: {type: static}
  - id: "static_983"
    shape: {type: sphere, radius: 1.3050471332639122}
    pose: {position: [50.12713272764518, -6.834391376705029, 8.517398293165902], orientation_wxyz: [-0.024148388351643457, -0.6261624401502158, 0.7379614262267423, -0.2505002740248763]}
    motion: {type: static}
  - id: "static_984"
    shape: {type: sphere, radius: 0.25558632665835695}
    pose: {position: [58.42223482356151, 8.274775633475151, 0.19171039721898153], orientation_wxyz: [0.5059200289023701, -0.42462952946271776, -0.2605329413212259, -0.7041713382055581]}
    motion: {type: static}
  - id: "static_985"
    shape: {type: sphere, radius: 0.6603564005468741}
    pose: {position: [48.768042446181006, -2.1910060229132604, 8.265523195271312], orientation_wxyz: [-0.14869567110656678, 0.4301301905284509, 0.7582664920977944, 0.46680782293341194]}
    motion: {type: static}
  - id: "static_986"
    shape: {type: sphere, radius: 0.28233403478369107}
    pose: {position: [51.12038150278001, 5.991689167420667, 3.8873629772658957], orientation_wxyz: [0.5462338593528525, 0.1960686254303704, -0.7038546254602998, 0.4096026504265743]}
    motion: {type: static}
  - id: "static_987"
    shape: {type: sphere, radius: 1.2886407473275132}
    pose: {position: [50.25881532696553, 5.810725992593692, 9.506620851393109], orientation_wxyz: [-0.38042605640749894, -0.5887943495283351, 0.4399390276970615, -0.5612939350097303]}
    motion: {type: static}
  - id: "static_988"
    shape: {type: sphere, radius: 0.8845770218770701}
    pose: {position: [57.18777075946453, 6.65892505201527, 3.4542105653894795], orientation_wxyz: [0.45857083023355155, 0.027987289136645027, -0.7931484785802057, -0.39980619834064385]}
    motion: {type: static}
